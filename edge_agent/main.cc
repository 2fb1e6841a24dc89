// plugtherm-edge: the thermostat's process. See edge_agent/edge_agent.h.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <fmt/format.h>

#include "core/dds/domain_flag.h"
#include "core/dds/dds_node.h"
#include "core/util/cli_values.h"
#include "edge_agent/edge_agent.h"
#include "plugtherm/version.h"
#include "core/util/console.h"

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using plugtherm::edge::AgentConfig;
  AgentConfig config;
  config.domain_id = plugtherm::dds::DomainFromEnvironment(0);
  std::string config_file, trainer, variant;
  CLI::App app{"plugtherm-edge: the learning thermostat's agent (one zone)"};
  app.set_version_flag("--version", "plugtherm-edge " PLUGTHERM_VERSION);
  app.add_option("--config", config_file, "TOML configuration (deploy/config/edge.example.toml)");
  // Flags override the file: parse the file first, then apply each flag given. Only their
  // syntax is checked here; the values then pass the same rules as the file's (ValidateAgentConfig).
  std::string zone;
  int domain = -1;
  double tradeoff = 0, timeout = 0;
  uint64_t seed = 0;
  int precondition = 0;
  std::string occupancy;
  std::string state_dir, profile, security, link;
  bool lockstep = false;
  using plugtherm::cli::kCount;
  using plugtherm::cli::kFiniteNumber;
  app.add_option("--controller", variant, "learning controller: nfq (default), nfq-paper, pmv-rule or nfq-network; the file's keys apply on top")
      ->check(plugtherm::cli::kControllerName);
  app.add_option("--zone", zone, "zone id (key zone_id)");
  app.add_option("--domain", domain, "DDS domain id (default: PLUGTHERM_DOMAIN_ID or 0)")->check(plugtherm::dds::kDomainIdFlag);
  app.add_option("--profile", profile, "Fast DDS XML profile (default: FASTRTPS_DEFAULT_PROFILES_FILE or loopback)");
  app.add_option("--link", link, "DDS timing preset: loopback, lan or wifi (key dds_link; default: lan with a profile, else loopback)");
  app.add_option("--security", security, "DDS-Security folder, identity edge-<zone> (key security_dir; deploy/security/make-pki.sh)");
  app.add_option("--state-dir", state_dir, "where book.sqlite and models.sqlite live");
  app.add_option("--trainer", trainer, "embedded or remote")->check(CLI::IsMember({"embedded", "remote"}));
  CLI::Option* timeout_flag = app.add_option("--remote-timeout", timeout,
                                             "seconds to wait for the trainer service before training locally (key remote_timeout_s)")
                                  ->check(kFiniteNumber);
  CLI::Option* tradeoff_flag = app.add_option("--tradeoff", tradeoff, "0 comfort .. 1 energy")->check(kFiniteNumber);
  CLI::Option* seed_flag = app.add_option("--seed", seed, "seed of every random choice")->check(kCount);
  app.add_option("--occupancy", occupancy, "the week's occupied hours, e.g. 'mon-fri 07-09 17-23; sat-sun 08-23' (key occupancy)");
  CLI::Option* precondition_flag =
      app.add_option("--precondition-hours", precondition, "hours before occupancy the heat pump may run (key precondition_hours)")
          ->check(kCount);
  app.add_flag("--lockstep", lockstep, "simulated time: follow ZoneState.time_s instead of the wall clock");
  bool exit_with_parent = false;
  app.add_flag("--exit-with-parent", exit_with_parent, "stop when the parent process is gone (plugtherm-sim uses it)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return plugtherm::FinishStdout("plugtherm-edge", app.exit(e));  // --help and --version write stdout
  }

  if (!variant.empty()) config.controller = plugtherm::control::PresetConfig(*plugtherm::control::ParseControllerVariant(variant));
  if (!config_file.empty()) {
    if (auto s = plugtherm::edge::LoadAgentConfig(config_file, config); !s.ok()) {
      plugtherm::PrintErr("plugtherm-edge: {}\n", s.ToString());
      return 2;
    }
  }
  if (!variant.empty() && variant != plugtherm::control::ToString(config.controller.variant)) {
    plugtherm::PrintErr("plugtherm-edge: {} names controller {}, --controller says {}\n", config_file,
               plugtherm::control::ToString(config.controller.variant), variant);
    return 2;
  }
  if (!zone.empty()) config.zone_id = zone;
  if (domain >= 0) config.domain_id = domain;
  if (!profile.empty()) config.profile_file = profile;
  if (!link.empty()) config.dds_link = link;
  if (!state_dir.empty()) config.state_dir = state_dir;
  if (!security.empty()) config.security_dir = security;
  if (!trainer.empty()) config.trainer = trainer == "remote" ? plugtherm::edge::TrainerMode::kRemote : plugtherm::edge::TrainerMode::kEmbedded;
  if (timeout_flag->count() > 0) config.remote_timeout_s = timeout;
  if (tradeoff_flag->count() > 0) config.controller.tradeoff = tradeoff;
  if (seed_flag->count() > 0) config.controller.seed = seed;
  if (!occupancy.empty()) {
    auto week = plugtherm::control::WeekSchedule::Parse(occupancy);
    if (!week.ok()) {
      plugtherm::PrintErr("plugtherm-edge: --occupancy: {}\n", week.status().message());
      return 2;
    }
    config.controller.occupancy = *week;
  }
  if (precondition_flag->count() > 0) config.controller.precondition_hours = precondition;
  if (lockstep) config.lockstep = true;
  if (exit_with_parent) config.exit_with_parent = true;

  auto agent = plugtherm::edge::EdgeAgent::Create(config);
  if (!agent.ok()) {
    plugtherm::PrintErr("plugtherm-edge: {}\n", agent.status().ToString());
    return 2;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  if (auto s = (*agent)->Run(g_stop); !s.ok()) {
    fmt::print(stderr, "plugtherm-edge: {}\n", s.ToString());
    return 3;
  }
  return 0;
}
