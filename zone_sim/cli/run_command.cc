#include "zone_sim/cli/run_command.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <fmt/format.h>
#include <memory>
#include <thread>

#include "core/dds/security.h"
#include "core/util/cli_values.h"
#include "core/dds/domain_flag.h"
#include "zone_sim/cli/data_paths.h"
#include "zone_sim/cli/scenario_inputs.h"
#include "zone_sim/distributed/distributed_run.h"
#include "zone_sim/experiment/report.h"
#include "core/util/console.h"
#include "edge_agent/sources/running_state.h"

namespace plugtherm::sim::cli {
namespace {

struct RunArgs {
  ScenarioArgs scenario;
  std::string season = "winter";
  std::string controller;
  double tradeoff = 0.5;
  uint64_t seed = 1;
  int zones = 1;
  uint64_t threads = std::max(1u, std::thread::hardware_concurrency());
  int days = 0;
  std::string json;
  std::string csv;
  bool distributed = false;
  std::string mqtt;
  bool no_energy_meter = false;
  std::string state_dir;
  int domain = -1;
  bool resume = false;
  std::string child_prefix;
  int trainers = 1;
  std::string security;
  std::optional<double> occupant_preference;
  std::optional<int> precondition_hours;
};

// What makes two distributed runs the same run: every argument that changes a result, and the
// trainers, which change none but the state dir's layout (trainer, or trainer0, trainer1, ...).
std::string RunManifest(const RunArgs& a) {
  auto absolute = [](const std::string& p) { return p.empty() ? p : std::filesystem::absolute(p).string(); };
  return fmt::format("building {}\nweather {}\ncontroller-config {}\nseason {}\ncontroller {}\ntradeoff {}\nseed {}\n"
                     "zones {}\ndays {}\nno-energy-meter {}\ntariff {}\nprecondition-hours {}\n{}",
                     absolute(a.scenario.building), absolute(a.scenario.weather), absolute(a.scenario.controller_config),
                     a.season, a.controller, a.tradeoff, a.seed, a.zones, a.days, a.no_energy_meter, a.scenario.tariff,
                     a.precondition_hours ? std::to_string(*a.precondition_hours) : "config",
                     a.trainers == 1 ? "" : fmt::format("trainers {}\n", a.trainers));
}

// What the heat pump's plate says, as a user puts it in [device] rated_power_w: its electric
// power at the EN 14511 rating point of the season's side (A7/W35 heating, A35/W7 cooling).
Result<double> DeviceRatedPowerW(const building::HeatPump& hvac, experiment::Season season) {
  const double w = season == experiment::Season::kSummer ? hvac.cooling_capacity_w / hvac.CoolingCop(35)
                                                         : hvac.heating_capacity_w / hvac.HeatingCop(7);
  if (!(w > 0 && w <= edge::kMaxRatedPowerW))
    return Status::InvalidArgument(fmt::format("run: --no-energy-meter needs a heat pump of at most {:.0f} W rated power; "
                                               "this building's is {:.0f} W (an ideal system has no plate)",
                                               edge::kMaxRatedPowerW, w));
  return w;
}

int RunRunCommand(const RunArgs& a) {
  auto inputs = LoadScenario(a.scenario);
  if (!inputs.ok()) return Fail(inputs.status());
  auto season = experiment::ParseSeason(a.season);
  if (!season.ok()) return Fail(season.status());
  auto controller = controllers::ParseControllerSpec(a.controller);
  if (!controller.ok()) return Fail(controller.status());

  experiment::RunOptions o;
  o.building = &inputs->building;
  o.weather = &inputs->weather;
  o.tariff = inputs->Tariff();
  o.season = *season;
  o.days = a.days;
  o.zones = a.zones;
  o.threads = static_cast<int64_t>(std::min<uint64_t>(a.threads, INT64_MAX));
  o.seed = a.seed;
  o.controller = *controller;
  auto config = inputs->Controller(controller->variant);
  if (!config.ok()) return Fail(config.status());
  o.config = *config;
  o.config.tradeoff = a.tradeoff;
  o.config.seed = a.seed;
  if (a.precondition_hours) o.config.precondition_hours = *a.precondition_hours;
  o.record_trajectory = !a.csv.empty();
  if (a.occupant_preference) {
    o.occupant.emplace();
    o.occupant->preference = *a.occupant_preference;
  }
  if (o.occupant && (a.distributed || !a.mqtt.empty()))
    return Fail(Status::InvalidArgument("run: --occupant-preference runs in-process (the occupant turns the simulator's own thermostat)"));
  distributed::CosimOptions cosim;
  cosim.mqtt_url = a.mqtt;
  if (a.no_energy_meter) {
    auto rated = DeviceRatedPowerW(inputs->building.hvac, *season);
    if (!rated.ok()) return Fail(rated.status());
    if (a.mqtt.empty()) return Fail(Status::InvalidArgument("run: --no-energy-meter is the house over --mqtt without a meter"));
    cosim.no_energy_meter = true;
    cosim.device_rated_power_w = *rated;
  }
  cosim.state_dir = a.state_dir;
  cosim.domain_id = a.domain;
  cosim.bin_dir = ExecutableDir();
  cosim.controller_config_file = a.scenario.controller_config;
  cosim.run_manifest = RunManifest(a);
  cosim.resume = a.resume;
  cosim.child_prefix = a.child_prefix;
  cosim.trainers = a.trainers;
  if (a.trainers != 1 && !a.distributed && a.mqtt.empty())
    return Fail(Status::InvalidArgument("run: --trainers splits the zones of a --distributed run"));
  cosim.security_dir = a.security;
  if (!a.security.empty() && !a.distributed)
    return Fail(Status::InvalidArgument("run: --security secures the DDS of a --distributed run"));
  if (Status s = dds::CheckSecurityDir(a.security, dds::kSimIdentity, "run: --security"); !s.ok()) return Fail(s);
  if (!a.child_prefix.empty() && !a.distributed)
    return Fail(Status::InvalidArgument("run: --child-prefix starts the processes of a --distributed run"));
  if (a.resume && !a.distributed) return Fail(Status::InvalidArgument("run: --resume continues a --distributed run"));
  const bool distributed = a.distributed || !a.mqtt.empty();
  auto r = distributed ? distributed::RunDistributedSeason(o, cosim) : experiment::RunSeason(o);
  if (!r.ok()) return Fail(r.status());
  const nlohmann::json j = experiment::RunToJson(o, *r);
  if (Status s = experiment::WriteJson(a.json, j); !s.ok()) return Fail(s);
  if (!a.csv.empty()) {
    if (Status s = experiment::WriteTrajectoryCsv(a.csv, *r); !s.ok()) return Fail(s);
  }
  PrintErr("{} {} tr={} seed={}: {:.1f} kWh, mean |PMV| {:.3f}, {} retrains ({:.1f} s) -> {}\n",
             a.controller, a.season, a.tradeoff, a.seed, r->total.energy_kwh, r->total.mean_abs_pmv, r->total.retrains,
             r->wall_seconds, a.json);
  return 0;
}

}  // namespace

void RegisterRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "simulate one season under one controller and write its KPIs");
  AddScenarioOptions(*cmd, args->scenario);
  cmd->add_option("--season", args->season,
                  "winter (1 Jan - 31 Mar), summer (1 Jun - 31 Aug) or year (from 1 Jan; a seasonal heat pump's mode "
                  "is the thermostat's changeover)")
      ->check(CLI::IsMember({"winter", "summer", "year"}));
  cmd->add_option("--controller", args->controller, "rbc:C, schedule, nfq, nfq-paper, pmv-rule, nfq-network or oracle")->required();
  cmd->add_option("--tradeoff", args->tradeoff, "0 comfort only .. 1 energy only")->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--seed", args->seed, "seed of every random choice")->check(plugtherm::cli::kCount);
  cmd->add_option("--zones", args->zones, "zones side by side, each with its own controller")->check(CLI::Range(1, 1024));
  cmd->add_option("--threads", args->threads,
                  "in-process zones stepped on this many threads (default: the cores); the results do not depend on it")
      ->check(plugtherm::cli::kCount);
  cmd->add_option("--days", args->days, "only the first N days of the season")->check(CLI::Range(1, 365));
  cmd->add_option("--json", args->json, "KPIs as JSON")->required();
  cmd->add_option("--occupant-preference", args->occupant_preference,
                  "an occupant per zone who feels neutral at this PMV (e.g. 0.4: likes it warm) and changes the set-point by hand")
      ->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--csv", args->csv, "every step of zone 0 as CSV");
  cmd->add_option("--precondition-hours", args->precondition_hours,
                  "every controller may run the heat pump this many hours before occupancy (key precondition_hours; "
                  "comfort counts occupied hours, energy every hour)");
  cmd->add_flag("--distributed", args->distributed,
                "run a trainer and one plugtherm-edge per zone as processes over DDS, in lockstep");
  cmd->add_option("--mqtt", args->mqtt,
                  "distributed, the simulator acting as the house over this MQTT broker (mqtt://HOST:PORT): "
                  "readings and set-points on MQTT, the trainer on DDS");
  cmd->add_flag("--no-energy-meter", args->no_energy_meter,
                "with --mqtt: the house sends no energy reading, only its heat pump's running state, as a radiator "
                "valve does; each agent estimates the energy from it and the heat pump's rated power");
  cmd->add_option("--state-dir", args->state_dir, "distributed: books, models and logs of the processes");
  cmd->add_option("--domain", args->domain, "distributed: DDS domain id (default: 1..99 from the process id; tests use 100..232)")
      ->check(dds::kDomainIdFlag);
  cmd->add_flag("--resume", args->resume,
                "distributed: continue the run that --state-dir holds (a state dir that holds a run is refused without it)");
  cmd->add_option("--child-prefix", args->child_prefix,
                  "distributed: words before each child's command, {child} = trainer or the zone id "
                  "(e.g. 'ip netns exec lan-{child}'; tests/lan/netns_lan.sh)")
      ->envname("PLUGTHERM_CHILD_PREFIX");
  cmd->add_option("--trainers", args->trainers,
                  "distributed: trainers that split the zones between them (children trainer0, trainer1, ...; "
                  "the result is the same with any number)")
      ->check(CLI::Range(1, distributed::kMaxCosimTrainers));
  cmd->add_option("--security", args->security,
                  "distributed: DDS-Security folder of deploy/security/make-pki.sh (identities sim, trainer, edge-<zone>)");
  cmd->final_callback([args] { throw CLI::RuntimeError(RunRunCommand(*args)); });
}

}  // namespace plugtherm::sim::cli
