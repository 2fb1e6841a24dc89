// plugtherm-trainer: the trainer service. See trainer_service/trainer_service.h.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <fmt/format.h>

#include "core/util/cli_values.h"
#include "core/control/controller_config_keys.h"
#include "core/dds/domain_flag.h"
#include "trainer_service/trainer_service.h"
#include "plugtherm/version.h"
#include "core/util/console.h"

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  plugtherm::trainer::TrainerConfig config;
  config.domain_id = plugtherm::dds::DomainFromEnvironment(0);
  CLI::App app{"plugtherm-trainer: stores transitions and retrains every zone's model"};
  app.set_version_flag("--version", "plugtherm-trainer " PLUGTHERM_VERSION);
  app.add_option("--domain", config.domain_id, "DDS domain id (default: PLUGTHERM_DOMAIN_ID or 0)")->check(plugtherm::dds::kDomainIdFlag);
  app.add_option("--profile", config.profile_file, "Fast DDS XML profile (default: FASTRTPS_DEFAULT_PROFILES_FILE or loopback)");
  app.add_option("--link", config.link, "DDS timing preset: loopback, lan or wifi (default: lan with a profile, else loopback)");
  app.add_option("--security", config.security_dir, "DDS-Security folder, identity trainer (deploy/security/make-pki.sh)");
  app.add_option("--state-dir", config.state_dir, "where book.sqlite and models.sqlite live");
  app.add_option("--workers", config.workers, "zones trained at once")->check(CLI::Range(1, 64));
  auto* id = app.add_option("--id", config.id,
                             "this trainer's name among the building's trainers, which split the zones between them; with it the "
                             "trainer listens a second for the others before it serves (default: trainer)");
  app.add_flag("--exit-with-parent", config.exit_with_parent, "stop when the parent process is gone (plugtherm-sim uses it)");
  std::string controller_config, variant = "nfq";
  app.add_option("--controller", variant, "the agents' learning controller: nfq, nfq-paper, pmv-rule or nfq-network")
      ->check(plugtherm::cli::kControllerName);
  app.add_option("--controller-config", controller_config,
                 "TOML of controller keys (network and NFQ); they must match the agents' (plugtherm-sim passes the same file)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return plugtherm::FinishStdout("plugtherm-trainer", app.exit(e));  // --help and --version write stdout
  }
  const auto v = *plugtherm::control::ParseControllerVariant(variant);
  config.controller = plugtherm::control::PresetConfig(v);
  if (!controller_config.empty()) {
    if (auto s = plugtherm::control::LoadControllerConfig(controller_config, config.controller); !s.ok()) {
      plugtherm::PrintErr("plugtherm-trainer: {}\n", s.ToString());
      return 2;
    }
  }
  if (config.controller.variant != v) {
    plugtherm::PrintErr("plugtherm-trainer: {} names controller {}, --controller says {}\n", controller_config,
               plugtherm::control::ToString(config.controller.variant), variant);
    return 2;
  }
  if (id->count() > 0) config.settle_ms = plugtherm::trainer::kSettleMs;
  auto service = plugtherm::trainer::TrainerService::Create(config);
  if (!service.ok()) {
    plugtherm::PrintErr("plugtherm-trainer: {}\n", service.status().ToString());
    return 2;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  (*service)->Run(g_stop);
  return 0;
}
