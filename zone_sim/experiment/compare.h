// Every controller side by side on one house, over several seeds and whole seasons: the fixed
// set-points 20..27 C, the scheduled thermostat, the oracle and both learning controllers at
// tr = 0, 0.5 and 1, ranked by the objective J (objective.h). What a researcher needs to tell
// whether the learning thermostat earns its place: J against the best admissible fixed
// set-point chosen in hindsight and against the schedule, the oracle's share of the gain,
// |PMV| > 0.75, set-point changes and reversals per day, and the first week alone.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/control/controller_config.h"
#include "zone_sim/experiment/objective.h"
#include "zone_sim/experiment/run_summary.h"
#include "zone_sim/experiment/season_run.h"

namespace plugtherm::sim::experiment {

struct CompareOptions {
  const building::BuildingSpec* building = nullptr;
  const weather::WeatherSeries* weather = nullptr;
  const tariff::Tariff* tariff = nullptr;  // null: J's energy term is kWh (RunOptions::tariff)
  std::vector<Season> seasons = {Season::kWinter, Season::kSummer};
  std::vector<uint64_t> seeds = {1, 2, 3};
  std::vector<double> tradeoffs = {0.0, 0.5, 1.0};
  // The learning controllers to run; pmv-rule is nfq's own rule alone (its ablation).
  std::vector<std::string> learning = {"nfq-paper", "pmv-rule", "nfq"};
  control::ControllerConfig nfq;    // settings of `nfq` (tradeoff and seed are set per run)
  control::ControllerConfig paper;  // settings of `nfq-paper`
  // A learning controller's settings: pmv-rule and nfq-network are nfq's with their switches.
  control::ControllerConfig ConfigFor(const std::string& controller) const {
    if (controller == "nfq-paper") return paper;
    const auto v = control::ParseControllerVariant(controller);
    return v.ok() && control::IsDerivedFromNfq(*v) ? control::DeriveFromNfq(*v, nfq) : nfq;
  }
  // The fixed set-points and the schedule run at every start time, 0..nfq.precondition_hours
  // hours of warm-up, and each row shows its best in hindsight, as a user sets a start time; the
  // normalisers stay those of the fixed set-points at nfq's hours. False: nfq's hours only.
  bool best_start_times = true;
  int days = 0;                     // 0: whole seasons
  int first_days = 7;               // the "first week" window
  int threads = 2;
  std::function<void(const std::string&)> progress;
  // Where the runs happen. Empty: here, on `threads` threads. Else it is handed the plan's run
  // count and returns every run's summary in plan order, each made by RunCompareJob(options, i)
  // elsewhere (a cluster's task, zone_sim/cluster/slurm_runner.h); the report is the same.
  std::function<Result<std::vector<RunSummary>>(size_t runs)> run_jobs;
};

// One quantity over the seeds.
struct Spread {
  std::vector<double> values;  // per seed, in CompareOptions::seeds order
  double mean = 0, min = 0, max = 0;
};

struct ControllerRow {
  std::string controller;  // rbc:C, schedule, oracle, nfq, nfq-paper
  Spread j, first_days_j, energy_kwh, cost_eur, mean_abs_pmv, share_over_075, changes_per_day, reversals_per_day, retrains;
  // Shares of the occupied steps whose move the learnt parts chose: the response model or the
  // network (learnt), the network alone (network).
  Spread learnt_share, network_share;
  // A year with a seasonal heat pump (Kpis::changeover): days in the wrong mode, and the worst
  // week's; empty spreads otherwise.
  bool changeover = false;
  Spread wrong_mode_days, worst_week_wrong_mode_days;
  double energy_savings_pct = 0, comfort_savings_pct = 0;  // of the means, against the RBC mean
  double oracle_share = 0;                                  // (1 - J) / (1 - J_oracle), of the means
  bool admissible = false;  // mean share of |PMV| > 0.75 at most 5 %
  // The fixed set-points and the schedule: the hours of warm-up of this row (its best in the
  // cell with CompareOptions::best_start_times). -1: a learning controller or the oracle.
  int warm_up_hours = -1;
  // "rbc:22 (3 h)": the controller and, for a baseline, its start time.
  std::string Label() const;
};

struct CompareCell {
  Season season = Season::kWinter;
  double tradeoff = 0;
  std::vector<ControllerRow> rows;
  std::string best_fixed;  // the admissible fixed set-point (Label()) with the lowest mean J ("" if none)
  double best_fixed_j = 0, schedule_j = 0, oracle_j = 0;
  const ControllerRow* Find(const std::string& controller) const;
};

struct CompareResult {
  std::vector<CompareCell> cells;  // season-major, then tradeoff
  std::vector<uint64_t> seeds;
  std::string tariff;  // tariff::BillingSource: what J's energy term is
  double wall_seconds = 0;
};

Result<CompareResult> RunCompare(const CompareOptions& options);

// The plan's runs, numbered 0..CompareJobCount - 1 in the order RunCompare makes them: the
// plan depends on the options alone, so a task given the same options and its number runs the
// same run as the in-process comparison would.
size_t CompareJobCount(const CompareOptions& options);
Result<RunSummary> RunCompareJob(const CompareOptions& options, size_t index);

}  // namespace plugtherm::sim::experiment
