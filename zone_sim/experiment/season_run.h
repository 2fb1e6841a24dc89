// One experiment of the paper's protocol: a season (winter 1 Jan - 31 Mar, summer 1 Jun -
// 31 Aug, or a whole year from 1 Jan) of 10-minute steps on one or several zones, each under its own controller, after a
// week's warm-up under a plain thermostat, with the KPIs of DESIGN.md section 6.
// In-process: this layer neither includes nor links Fast DDS. A distributed run (an edge agent
// per zone over DDS) is zone_sim/distributed/distributed_run.h, which drives this same loop.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/changeover.h"
#include "core/control/controller_config.h"
#include "core/tariff/tariff.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/controllers/controller_factory.h"
#include "zone_sim/occupants/occupant.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::experiment {

// Winter heats and summer cools a seasonal heat pump, as the paper's seasons do; a year leaves
// its mode to the thermostat's automatic changeover (control/changeover.h), which every
// controller shares, so that none is told the season.
enum class Season { kWinter, kSummer, kYear };
Result<Season> ParseSeason(const std::string& text);
const char* ToString(Season s);
int64_t SeasonStartSecond(Season s);  // seconds of the year
int SeasonDays(Season s);             // 90, 92 or 365

struct RunOptions {
  const building::BuildingSpec* building = nullptr;
  const weather::WeatherSeries* weather = nullptr;
  Season season = Season::kWinter;
  int days = 0;   // 0: the whole season
  int zones = 1;
  // In-process zones are stepped on this many threads (1..256, at most one per zone is used);
  // the results are identical for any count. A distributed run steps on one.
  int64_t threads = 1;
  uint64_t seed = 1;
  controllers::ControllerSpec controller;
  control::ControllerConfig config;  // tradeoff, seed etc. for nfq and oracle; hours follow the building
  // What each step's electricity costs; null: tariff::kDefaultFlatEurKwh, and J's energy term
  // stays the energy (objective.h).
  const tariff::Tariff* tariff = nullptr;
  std::string book_dir;              // NFQ books as files here; empty: in memory
  bool record_trajectory = false;    // every step of zone 0
  // One occupant per zone who changes the set-point by hand (learning controllers only).
  std::optional<occupants::OccupantSpec> occupant;
  std::function<void(int day, int days)> progress;  // called after each simulated day
  // The thermostat's changeover in a year with a seasonal heat pump (every controller's).
  control::ChangeoverOptions changeover;
};

struct Kpis {
  double energy_kwh = 0;
  double energy_kwh_m2 = 0;
  double cost_eur = 0;  // every step's electricity at its price (RunOptions::tariff)
  double mean_abs_pmv = 0;
  double frac_abs_pmv_gt_0_5 = 0;
  double frac_abs_pmv_gt_0_75 = 0;
  double discomfort_kh = 0;
  int64_t occupied_steps = 0;
  int64_t retrains = 0;
  int64_t terminal_events = 0;
  double msatd = 0;
  // Occupied steps whose move the network chose (network or network-kept-rule), and those in
  // which it departed from the rule's move (network).
  int64_t network_decisions = 0;
  int64_t network_departures = 0;
  // Occupied steps decided by the rule on its learnt response model's prediction.
  int64_t model_decisions = 0;
  // The coldest room air while unoccupied (NaN: no such step): an idle zone is heated to the
  // frost limit (control::kDefaultFrostProtectionC), its energy counted.
  double min_indoor_unoccupied_c = NAN;
  // A year with a seasonal heat pump (zone_sim/experiment/mode_check.h): the changeover's mode
  // switches (the warm-up week's too), the days it worked the wrong way, and the most such days
  // in one week. In a run's total the first two are summed over the zones (zone-days) and the
  // third is the worst zone's; every zone is judged against the need of zone 0's people.
  bool changeover = false;  // false: the season set the mode, and the three are not reported
  int64_t mode_changes = 0;
  int64_t wrong_mode_days = 0;
  int64_t worst_week_wrong_mode_days = 0;
};

struct TrajectoryPoint {
  LocalSeconds time;
  double outdoor_c, ghi_w_m2, air_c, mean_radiant_c, rh_pct, pmv, setpoint_c, energy_kwh, cost_eur;
  bool occupied;
  control::SetpointSource source;
};

struct RunResult {
  Kpis total;                  // energy summed over zones, comfort over all zones' occupied steps
  std::vector<Kpis> per_zone;
  std::vector<TrajectoryPoint> trajectory;  // zone 0, when recorded
  std::vector<double> daily_msatd;          // zone 0, mean squared TD per day (NFQ only)
  uint64_t seed = 0;
  double wall_seconds = 0;
  double stepping_seconds = 0;  // the season's steps alone (no set-up, warm-up or shutdown)
  int64_t zone_steps = 0;       // zones x season steps
  int threads = 1;              // threads that stepped the zones
  bool distributed = false;  // set by the distributed runner, with the two counts below
  int setpoint_misses = 0;   // distributed runs: steps a zone's agent did not answer in time
  int restarts = 0;          // distributed runs: processes restarted after dying
  // With an occupant: what each zone's did, and the preference its controller learnt.
  std::vector<occupants::OccupantReport> occupants;
  std::vector<double> learnt_preference;
};

// One zone of a run: its id and its controller's settings (the run's, with the building's
// occupied hours and the zone's own seed).
struct ZoneSetup {
  std::string zone_id;  // "zone0", "zone1", ...
  control::ControllerConfig config;
};

// The zones of a run whose options pass every rule (building and weather given, the zone and
// thread counts, the controller's settings and its period equal to the simulator's step); else
// the first error.
Result<std::vector<ZoneSetup>> PlanZones(const RunOptions& options);

// Where the zones' controllers live. RunSeason makes them in this process unless it is given a
// host; the distributed runner's host puts each zone's controller in an edge agent process.
// Controllers are called from options.threads threads at once, each zone's from one thread at a
// time; status() from all of them.
class ControllerHost {
 public:
  virtual ~ControllerHost() = default;
  virtual Result<std::unique_ptr<controllers::ZoneController>> Make(const ZoneSetup& zone) = 0;
  // Checked after every collected command: an error stops the run with it.
  virtual Status status() const = 0;
  // After the last step, before the controllers' stats are read: nothing may be left in flight.
  virtual Status Finish() = 0;
};

Result<RunResult> RunSeason(const RunOptions& options, ControllerHost* host = nullptr);

}  // namespace plugtherm::sim::experiment
