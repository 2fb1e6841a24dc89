// The paper's Table 1 experiment (sections 5-6), pure: options -> runs -> results. For winter
// and summer it runs the fixed set-points 20..27 C, a scheduled thermostat, the oracle and the
// learning controllers (nfq-paper, the paper's method as published; nfq, the product's; and
// pmv-rule, nfq's rule alone, its ablation) at
// tr = 0, 0.5, 1, and views each season's runs as savings against the mean of the fixed
// set-points. It writes no file; table1_report.h turns the runs into the report.
#pragma once

#include <cstddef>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "core/control/controller_config.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/controllers/controller_factory.h"
#include "zone_sim/experiment/season_run.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::experiment {

inline constexpr double kTable1Tradeoffs[] = {0.0, 0.5, 1.0};
inline constexpr size_t kTable1TradeoffCount = std::size(kTable1Tradeoffs);
inline constexpr size_t kTable1MidTradeoff = 1;  // kTable1Tradeoffs[1] = 0.5, what the baselines run at
inline constexpr Season kTable1Seasons[] = {Season::kWinter, Season::kSummer};

// Paper Table 1, (winter, summer) per trade-off 0, 0.5, 1.
struct Table1PaperRow { double retrains[2], msatd[2], energy_pct[2], comfort_pct[2]; };
inline constexpr Table1PaperRow kTable1Paper[] = {
    {{180, 112}, {0.0135, 0.0068}, {-7.8, 10.8}, {11.9, 41.8}},
    {{207, 157}, {0.0198, 0.0159}, {28.4, 32.4}, {-3.9, 27.4}},
    {{303, 223}, {0.0284, 0.0322}, {59.2, 48.3}, {-23.3, 5.8}},
};

struct Table1Options {
  const building::BuildingSpec* building = nullptr;
  const weather::WeatherSeries* weather = nullptr;
  const tariff::Tariff* tariff = nullptr;  // bills every run (cost_eur); Table 1's savings stay kWh and PMV
  uint64_t seed = 1;
  // The learning controllers' settings; tradeoff and seed are set per run.
  control::ControllerConfig paper;  // nfq-paper
  control::ControllerConfig nfq;    // nfq
  int days = 0;     // 0: whole seasons
  int threads = 2;
  std::function<void(const std::string&)> progress;  // one line per finished run, called under a lock
  // Where the runs happen. Empty: here, on `threads` threads. Else it is handed the plan's run
  // count and returns every run's result in plan order, each made by RunTable1Job(options, i)
  // elsewhere (a cluster's task, zone_sim/cluster/slurm_runner.h) and holding at least what
  // table1_record.h carries; the report is the same.
  std::function<Result<std::vector<RunResult>>(size_t runs)> run_jobs;
};

// One run of the table: a controller in a season at a trade-off.
struct Table1Run {
  Season season;
  controllers::ControllerSpec controller;
  size_t tradeoff_index = kTable1MidTradeoff;  // into kTable1Tradeoffs
  double tradeoff() const { return kTable1Tradeoffs[tradeoff_index]; }
  std::string label;
  RunResult result;
  Status status;
};

// Every run of the table, in a fixed order (the slow learning runs first); the results do not
// depend on options.threads. Fails with the first failing run's status.
Result<std::vector<Table1Run>> RunTable1(const Table1Options& options);

// The plan's runs, numbered 0..Table1JobCount() - 1 in RunTable1's order: the plan is fixed,
// so a task given the same options and its number makes the run the in-process table would.
size_t Table1JobCount();
Result<RunResult> RunTable1Job(const Table1Options& options, size_t index);

// Trajectory points per day: RunSeason steps at the controllers' period (it refuses another).
size_t Table1StepsPerDay(const Table1Options& options);

// One season's runs. nfq: the paper's controller (nfq-paper); product: nfq; rule: pmv-rule (nfq's
// rule alone). Learning runs and
// the oracle are indexed like kTable1Tradeoffs. Points into the runs it was made from.
struct SeasonView {
  std::vector<const Table1Run*> rbc, nfq, product, rule, oracle;
  const Table1Run* schedule = nullptr;
  double rbc_energy = 0, rbc_pmv = 0;  // means over the fixed set-points
  double EnergySavings(const Table1Run* j) const;
  double ComfortSavings(const Table1Run* j) const;
  // Savings in the trade-off's own terms: 1 - (tr E / E_rbc + (1 - tr) |PMV| / |PMV|_rbc).
  double TradeoffGain(const Table1Run* j, double tr) const;
};

SeasonView ViewOf(const std::vector<Table1Run>& runs, Season season);

// Labels of the fixed set-points that beat `j` in energy and in comfort at once.
std::vector<std::string> Dominating(const SeasonView& v, const Table1Run* j);
// The fixed set-points that no other fixed set-point dominates (Dominating is empty), in order
// of energy: the front Fig. 5 draws as a line.
std::vector<const Table1Run*> FixedParetoFront(const SeasonView& v);

// part / whole in percent; NaN when whole is zero (the report prints it as n/a).
double Share(double part, double whole);

}  // namespace plugtherm::sim::experiment
