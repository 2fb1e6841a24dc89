#include "zone_sim/experiment/season_run.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "zone_sim/experiment/objective.h"
#include "zone_sim/weather/epw.h"
#include "core/control/frost_protection.h"

namespace plugtherm::sim::experiment {
namespace {

const std::string kData = PLUGTHERM_TEST_DATA_DIR;

struct Scenario {
  building::BuildingSpec building;
  weather::WeatherSeries weather;
};

const Scenario& Athens() {
  static const Scenario s = [] {
    auto b = building::LoadBuildingSpec(kData + "/buildings/athens_office.toml");
    auto w = weather::ReadEpw(kData + "/weather/GRC_Athens.167160_IWEC.epw");
    EXPECT_TRUE(b.ok() && w.ok());
    return Scenario{*b, weather::WeatherSeries(std::move(w).value())};
  }();
  return s;
}

RunResult Simulate(const std::string& controller, Season season, int days, int zones = 1, double tradeoff = 0.5,
              uint64_t seed = 1, const building::BuildingSpec* building = nullptr, int threads = 1) {
  RunOptions o;
  o.building = building != nullptr ? building : &Athens().building;
  o.weather = &Athens().weather;
  o.season = season;
  o.days = days;
  o.zones = zones;
  o.threads = threads;
  o.seed = seed;
  o.controller = *controllers::ParseControllerSpec(controller);
  o.config.tradeoff = tradeoff;
  o.record_trajectory = true;
  auto r = RunSeason(o);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return std::move(r).value();
}

TEST(SeasonRun, WarmerWinterSetpointCostsMoreEnergy) {
  double last = 0;
  for (int sp = 20; sp <= 27; ++sp) {
    const RunResult r = Simulate("rbc:" + std::to_string(sp), Season::kWinter, 14);
    EXPECT_GT(r.total.energy_kwh, last) << sp;
    last = r.total.energy_kwh;
  }
}

TEST(SeasonRun, ComfortIsBestNearNeutralSetpoints) {
  // Summer clothing 0.5 clo, 1.2 met: neutral near 24-25 C (ISO 7730 Table D.1 row 4).
  const double cold = Simulate("rbc:20", Season::kSummer, 14).total.mean_abs_pmv;
  const double mid = Simulate("rbc:24", Season::kSummer, 14).total.mean_abs_pmv;
  const double hot = Simulate("rbc:27", Season::kSummer, 14).total.mean_abs_pmv;
  EXPECT_LT(mid, cold);
  EXPECT_LT(mid, hot);
}

// Every step is billed at its own price: under a tariff free at night and 1 EUR/kWh by day, the
// bill is the day's energy alone; without a tariff it is the flat default's.
TEST(SeasonRun, EveryStepIsBilledAtItsPrice) {
  const auto csv = std::filesystem::temp_directory_path() / ("plugtherm_day_tariff_" + std::to_string(getpid()) + ".csv");
  std::string rows = "time,day_only\n";
  for (int day = 0; day < 365; ++day)
    rows += fmt::format("{},0\n{},1\n", day * 86400, day * 86400 + 7 * 3600) + fmt::format("{},0\n", day * 86400 + 22 * 3600);
  std::ofstream(csv) << rows;
  auto day_only = tariff::Tariff::Load(csv.string());
  ASSERT_TRUE(day_only.ok()) << day_only.status().ToString();
  RunOptions o;
  o.building = &Athens().building;
  o.weather = &Athens().weather;
  o.days = 4;
  o.controller = *controllers::ParseControllerSpec("schedule");
  o.record_trajectory = true;
  auto flat = RunSeason(o);
  o.tariff = &*day_only;
  auto billed = RunSeason(o);
  ASSERT_TRUE(flat.ok() && billed.ok());
  double day_kwh = 0, all_kwh = 0;
  for (const TrajectoryPoint& p : billed->trajectory) {
    const int hour = ToCivil(p.time).hour;
    if (hour >= 7 && hour < 22) day_kwh += p.energy_kwh;
    all_kwh += p.energy_kwh;
  }
  EXPECT_GT(all_kwh - day_kwh, 0.5) << "the schedule heats before 07:00 too: the night must cost nothing";
  EXPECT_NEAR(billed->total.cost_eur, day_kwh, 1e-9);
  EXPECT_NEAR(flat->total.cost_eur, tariff::kDefaultFlatEurKwh * flat->total.energy_kwh, 1e-9);
  std::filesystem::remove(csv);
}

// precondition_hours: every controller may heat before occupancy, the baselines to their own
// set-point; the first occupied hour is then warmer (its walls have warmed too), and the warm-up's
// energy is counted.
TEST(SeasonRun, BaselinesWarmUpBeforeOccupancy) {
  for (const char* controller : {"rbc:22", "schedule", "oracle"}) {
    RunOptions o;
    o.building = &Athens().building;
    o.weather = &Athens().weather;
    o.days = 5;
    o.controller = *controllers::ParseControllerSpec(controller);
    o.record_trajectory = true;
    auto cold = RunSeason(o);
    o.config.precondition_hours = 2;
    auto warmed = RunSeason(o);
    ASSERT_TRUE(cold.ok() && warmed.ok());
    auto first_hour = [](const RunResult& r, double& warm_up_kwh) {
      double pmv = 0;
      int n = 0;
      for (const TrajectoryPoint& p : r.trajectory) {
        const int hour = ToCivil(p.time).hour;
        if (hour == 4 || hour == 5) warm_up_kwh += p.energy_kwh;
        if (hour == 6) pmv += p.pmv, ++n;
      }
      return pmv / n;
    };
    double none = 0, used = 0;
    const double cold_pmv = first_hour(*cold, none), warmed_pmv = first_hour(*warmed, used);
    EXPECT_EQ(none, 0) << controller;
    EXPECT_GT(used, 0.5) << controller;
    EXPECT_GT(warmed_pmv, cold_pmv + 0.05) << controller << ": the first hour is no warmer";
    double every_hour_kwh = 0;
    for (const TrajectoryPoint& p : warmed->trajectory) every_hour_kwh += p.energy_kwh;
    EXPECT_NEAR(warmed->total.energy_kwh, every_hour_kwh, 1e-9) << controller << ": the warm-up's energy is not counted";
  }
}

// A building's week reaches every controller and the people: the home is empty on weekday
// middays and full at weekend middays, and the heat pump runs only in and just before occupancy.
TEST(SeasonRun, TheBuildingsWeekIsEveryonesSchedule) {
  auto home = building::LoadBuildingSpec(kData + "/buildings/athens_home.toml");
  ASSERT_TRUE(home.ok()) << home.status().ToString();
  ASSERT_EQ(home->occupancy.week.ToString(), "mon-fri 06-09 17-23; sat-sun 08-23");
  for (const char* controller : {"schedule", "nfq", "oracle"}) {
    const RunResult r = Simulate(controller, Season::kWinter, 7, 1, 0.5, 1, &*home);
    // 1-7 January 2021: Friday, Saturday, Sunday, Monday-Thursday.
    EXPECT_EQ(r.total.occupied_steps, (5 * 9 + 2 * 15) * 6) << controller;
    double weekday_noon_kwh = 0, weekend_noon_kwh = 0;
    for (const TrajectoryPoint& p : r.trajectory) {
      const CivilTime c = ToCivil(p.time);
      const bool weekend = c.day == 2 || c.day == 3;
      EXPECT_EQ(p.occupied, home->occupancy.week.IsOccupied(p.time)) << controller;
      if (c.hour >= 10 && c.hour < 14) (weekend ? weekend_noon_kwh : weekday_noon_kwh) += p.energy_kwh;
    }
    EXPECT_EQ(weekday_noon_kwh, 0) << controller << ": ran while the home was empty";
    EXPECT_GT(weekend_noon_kwh, 0) << controller << ": did not run while the home was full";
  }
}

// The light BESTEST zone in a Denver winter loses 6 K in ten minutes once the heat stops: frost
// protection holds every unoccupied hour at the limit, and its energy is counted.
TEST(SeasonRun, AnEmptyHouseIsKeptFromFreezing) {
  auto light = building::LoadBuildingSpec(kData + "/buildings/bestest600.toml");
  auto denver = weather::ReadEpw(kData + "/weather/725650TYCST.epw");
  ASSERT_TRUE(light.ok() && denver.ok());
  const weather::WeatherSeries weather(std::move(denver).value());
  RunOptions o;
  o.building = &*light;
  o.weather = &weather;
  o.days = 7;
  o.controller = *controllers::ParseControllerSpec("schedule");
  o.record_trajectory = true;
  auto r = RunSeason(o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_GE(r->total.min_indoor_unoccupied_c, control::kDefaultFrostProtectionC - 1e-9);
  EXPECT_LT(r->total.min_indoor_unoccupied_c, control::kDefaultFrostProtectionC + 0.5) << "it never came near: the test shows nothing";
  double frost_kwh = 0;
  for (const TrajectoryPoint& p : r->trajectory)
    if (p.source == control::SetpointSource::kUnoccupied) frost_kwh += p.energy_kwh;
  EXPECT_GT(frost_kwh, 1.0);
  EXPECT_NEAR(r->total.energy_kwh, [&] {
    double all = 0;
    for (const TrajectoryPoint& p : r->trajectory) all += p.energy_kwh;
    return all;
  }(), 1e-6);
}

TEST(SeasonRun, CountsOccupiedStepsOfTheSeason) {
  const RunResult r = Simulate("schedule", Season::kWinter, 3);
  EXPECT_EQ(r.total.occupied_steps, 3 * 15 * 6);
  EXPECT_EQ(r.trajectory.size(), 3u * 144u);
  EXPECT_EQ(ToCivil(r.trajectory.front().time).month, 1);
  EXPECT_EQ(ToCivil(r.trajectory.front().time).day, 1);
}

TEST(SeasonRun, LearningRunIsDeterministicAndSeeded) {
  const RunResult a = Simulate("nfq", Season::kSummer, 5, 1, 0.5, 4);
  const RunResult b = Simulate("nfq", Season::kSummer, 5, 1, 0.5, 4);
  const RunResult c = Simulate("nfq", Season::kSummer, 5, 1, 0.5, 5);
  EXPECT_EQ(a.total.energy_kwh, b.total.energy_kwh);
  EXPECT_EQ(a.total.mean_abs_pmv, b.total.mean_abs_pmv);
  EXPECT_NE(a.total.energy_kwh, c.total.energy_kwh);
  EXPECT_EQ(a.seed, 4u);
  EXPECT_GT(a.total.retrains, 0);
}

// The shipped default over four winter weeks at tr = 0 (comfort alone: J is mean |PMV| over
// the RBCs' mean, so mean |PMV| ranks the runs), against its own rule alone.
// `days` of the Athens office's winter, seed 1, with `controller` at `config`.
RunOptions AthensWinter(int days, const std::string& controller, control::ControllerConfig config) {
  RunOptions o;
  o.building = &Athens().building;
  o.weather = &Athens().weather;
  o.season = Season::kWinter;
  o.days = days;
  o.seed = 1;
  o.controller = *controllers::ParseControllerSpec(controller);
  o.config = std::move(config);
  return o;
}

RunResult Run(const RunOptions& o) {
  auto r = RunSeason(o);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return r.ok() ? std::move(r).value() : RunResult{};
}

RunResult DefaultRun(control::ControllerConfig config, const std::string& controller) {
  config.tradeoff = 0;
  return Run(AthensWinter(28, controller, config));
}

TEST(SeasonRun, TheShippedDefaultLearnsBeyondItsRule) {
  const auto nfq = control::PresetConfig(control::ControllerVariant::kNfq);
  const RunResult learned = DefaultRun(nfq, "nfq");
  const RunResult rule = DefaultRun(control::RuleAlone(nfq), "pmv-rule");
  // The first week is the rule's in both; the three weeks after carry the whole difference.
  EXPECT_LT(learned.total.mean_abs_pmv, 0.97 * rule.total.mean_abs_pmv)
      << "default " << learned.total.mean_abs_pmv << " vs its rule alone " << rule.total.mean_abs_pmv;
  // The same configuration with its learning (the response model) switched off is the rule.
  control::ControllerConfig off = nfq;
  off.anticipate = false;
  const RunResult unlearned = DefaultRun(off, "nfq");
  EXPECT_EQ(unlearned.total.mean_abs_pmv, rule.total.mean_abs_pmv);
  EXPECT_EQ(unlearned.total.energy_kwh, rule.total.energy_kwh);
}

// Three winter weeks of the home: the shipped default learns when to start warming, so it uses
// less energy than the same configuration running all its precondition_hours, and is no less
// comfortable, whatever the trade-off.
TEST(SeasonRun, TheDefaultLearnsWhenToWarmUp) {
  auto home = building::LoadBuildingSpec(kData + "/buildings/athens_home.toml");
  ASSERT_TRUE(home.ok()) << home.status().ToString();
  for (double tradeoff : {0.0, 1.0}) {
    control::ControllerConfig config = control::PresetConfig(control::ControllerVariant::kNfq);
    ASSERT_TRUE(config.learn_warm_up);
    config.tradeoff = tradeoff;
    RunOptions o = AthensWinter(21, "nfq", config);
    o.building = &*home;
    const RunResult learnt = experiment::Run(o);
    o.config.learn_warm_up = false;
    const RunResult all_hours = experiment::Run(o);
    EXPECT_LT(learnt.total.energy_kwh, 0.95 * all_hours.total.energy_kwh) << "tr " << tradeoff;
    EXPECT_LE(learnt.total.mean_abs_pmv, all_hours.total.mean_abs_pmv + 0.005) << "tr " << tradeoff;
  }
}

// BESTEST 900's ideal system heats and cools to one set-point, and at tr = 1 the rule's cheap
// side follows the way it last ran, so near the free-floating temperature it swapped sides
// step after step (45 reversals a day over the season). The reversal hold keeps the shipped
// default within the 6 a day a heat pump should see; the same weeks without it flap.
TEST(SeasonRun, AUnitThatHeatsAndCoolsDoesNotFlap) {
  auto heavy = building::LoadBuildingSpec(kData + "/buildings/bestest900.toml");
  ASSERT_TRUE(heavy.ok()) << heavy.status().ToString();
  control::ControllerConfig config = control::PresetConfig(control::ControllerVariant::kNfq);
  ASSERT_GT(config.reversal_hold_periods, 0);
  config.tradeoff = 1;
  RunOptions o = AthensWinter(28, "nfq", config);
  o.building = &*heavy;
  o.record_trajectory = true;
  const SetpointMoves held = CountMoves(experiment::Run(o));
  o.config.reversal_hold_periods = 0;
  const SetpointMoves free = CountMoves(experiment::Run(o));
  EXPECT_LE(held.reversals_per_day, 6.0) << "without the hold: " << free.reversals_per_day;
  EXPECT_GT(free.reversals_per_day, 12.0) << "without the hold these weeks do not flap, so they test nothing";
}

// Eight winter weeks with an occupant who likes it cooler than neutral (PMV -0.4) and turns the
// dial when uncomfortable: the shipped default learns from their changes, so by weeks 7-8 they
// have stopped, and they are more comfortable on their own scale than with the same controller
// ignoring them (learn_preference off).
RunResult OccupiedRun(bool learn) {
  control::ControllerConfig config = control::PresetConfig(control::ControllerVariant::kNfq);
  config.learn_preference = learn;
  RunOptions o = AthensWinter(56, "nfq", config);
  o.occupant.emplace();
  o.occupant->preference = -0.4;
  return Run(o);
}

TEST(SeasonRun, TheDefaultLearnsWhatItsOccupantWants) {
  const RunResult learnt = OccupiedRun(true);
  const RunResult ignored = OccupiedRun(false);
  ASSERT_EQ(learnt.occupants.size(), 1u);
  const auto& weeks = learnt.occupants[0].overrides_per_week;
  const auto& ignored_weeks = ignored.occupants[0].overrides_per_week;
  ASSERT_EQ(weeks.size(), 8u);
  const int64_t early = weeks[0] + weeks[1], late = weeks[6] + weeks[7];
  EXPECT_GT(early, 0);
  EXPECT_LE(10 * late, 3 * early) << "weeks 1-2: " << early << " changes, weeks 7-8: " << late;
  EXPECT_LT(late, ignored_weeks[6] + ignored_weeks[7]);
  EXPECT_LT(learnt.occupants[0].mean_abs_own_pmv, ignored.occupants[0].mean_abs_own_pmv);
  EXPECT_LT(learnt.learnt_preference[0], 0);
  EXPECT_EQ(ignored.learnt_preference[0], 0);
}

TEST(SeasonRun, SeveralZonesEachWithItsOwnController) {
  const RunResult r = Simulate("nfq", Season::kWinter, 3, 3);
  ASSERT_EQ(r.per_zone.size(), 3u);
  EXPECT_NEAR(r.total.energy_kwh, r.per_zone[0].energy_kwh + r.per_zone[1].energy_kwh + r.per_zone[2].energy_kwh, 1e-9);
  EXPECT_NE(r.per_zone[0].energy_kwh, r.per_zone[1].energy_kwh);  // own seeds, own occupants
}

TEST(SeasonRun, SharedWallsCoupleNeighbours) {
  // The same row of three zones (same seeds, same occupants) with and without its shared
  // walls: only the coupling differs, so the middle zone's heating must differ...
  building::BuildingSpec apart = Athens().building;
  apart.shared_wall_area_m2 = 0;
  const RunResult row = Simulate("rbc:21", Season::kWinter, 7, 3);
  const RunResult uncoupled = Simulate("rbc:21", Season::kWinter, 7, 3, 0.5, 1, &apart);
  EXPECT_GT(std::abs(row.per_zone[1].energy_kwh - uncoupled.per_zone[1].energy_kwh), 1e-3);
  // ...and without it the first zone of the row is the lone zone, to the last bit.
  const RunResult lone = Simulate("rbc:21", Season::kWinter, 7, 1);
  EXPECT_EQ(uncoupled.per_zone[0].energy_kwh, lone.per_zone[0].energy_kwh);
}

void ExpectSameKpis(const Kpis& a, const Kpis& b, const std::string& where) {
  EXPECT_EQ(a.energy_kwh, b.energy_kwh) << where;
  EXPECT_EQ(a.energy_kwh_m2, b.energy_kwh_m2) << where;
  EXPECT_EQ(a.mean_abs_pmv, b.mean_abs_pmv) << where;
  EXPECT_EQ(a.frac_abs_pmv_gt_0_5, b.frac_abs_pmv_gt_0_5) << where;
  EXPECT_EQ(a.frac_abs_pmv_gt_0_75, b.frac_abs_pmv_gt_0_75) << where;
  EXPECT_EQ(a.discomfort_kh, b.discomfort_kh) << where;
  EXPECT_EQ(a.occupied_steps, b.occupied_steps) << where;
  EXPECT_EQ(a.retrains, b.retrains) << where;
  EXPECT_EQ(a.terminal_events, b.terminal_events) << where;
  EXPECT_EQ(a.msatd, b.msatd) << where;
}

// Zones on several threads: every KPI of every zone, the totals and zone 0's daily TD are the
// one-thread run's, bit for bit, with the zones coupled (lockstep) and apart (independent).
TEST(SeasonRun, ZonesGiveTheSameResultsOnAnyNumberOfThreads) {
  building::BuildingSpec apart = Athens().building;
  apart.shared_wall_area_m2 = 0;
  for (const building::BuildingSpec* b : {&Athens().building, static_cast<const building::BuildingSpec*>(&apart)}) {
    const std::string row = b->shared_wall_area_m2 > 0 ? "coupled" : "apart";
    const RunResult one = Simulate("nfq", Season::kWinter, 3, 5, 0.5, 2, b, 1);
    ASSERT_GT(one.total.retrains, 0);
    EXPECT_EQ(one.threads, 1);
    for (int threads : {2, 3, 5}) {
      const RunResult many = Simulate("nfq", Season::kWinter, 3, 5, 0.5, 2, b, threads);
      const std::string where = row + fmt::format(", {} threads", threads);
      EXPECT_EQ(many.threads, threads) << where;
      ExpectSameKpis(one.total, many.total, where + ", total");
      ASSERT_EQ(many.per_zone.size(), one.per_zone.size());
      for (size_t i = 0; i < one.per_zone.size(); ++i)
        ExpectSameKpis(one.per_zone[i], many.per_zone[i], where + fmt::format(", zone {}", i));
      EXPECT_EQ(one.daily_msatd, many.daily_msatd) << where;
      EXPECT_EQ(one.trajectory.size(), many.trajectory.size()) << where;
    }
  }
}

TEST(SeasonRun, RefusesThreadCountsOutsideTheRange) {
  RunOptions o;
  o.building = &Athens().building;
  o.weather = &Athens().weather;
  o.days = 1;
  o.controller = *controllers::ParseControllerSpec("rbc:21");
  for (int64_t threads : {0, 257, -1}) {
    o.threads = threads;
    auto r = RunSeason(o);
    ASSERT_FALSE(r.ok()) << threads;
    EXPECT_NE(r.status().message().find(fmt::format("run: threads = {} outside 1..256", threads)), std::string::npos)
        << r.status().message();
  }
}

TEST(SeasonRun, OracleBeatsTheMeanOfFixedSetpointsInBothObjectives) {
  double energy = 0, pmv = 0;
  for (int sp = 20; sp <= 27; ++sp) {
    const RunResult r = Simulate("rbc:" + std::to_string(sp), Season::kSummer, 7);
    energy += r.total.energy_kwh / 8;
    pmv += r.total.mean_abs_pmv / 8;
  }
  const RunResult oracle = Simulate("oracle", Season::kSummer, 7);
  EXPECT_LT(oracle.total.energy_kwh, energy);
  EXPECT_LT(oracle.total.mean_abs_pmv, 0.5 * pmv);
}

// The oracle plans the day ahead and picks its own start time within the warm-up hours: with
// comfort alone it is more comfortable than every fixed set-point at every start time, and with
// energy alone it uses no more than the lowest set-point that never warms up (within the first
// morning's walk down from its initial set-point; with no start time of its own it used 22 % more).
TEST(SeasonRun, TheOraclePlansTheDayAndItsStartTime) {
  auto run = [](const std::string& controller, double tradeoff, int hours) {
    RunOptions o;
    o.building = &Athens().building;
    o.weather = &Athens().weather;
    o.days = 14;
    o.controller = *controllers::ParseControllerSpec(controller);
    o.config.tradeoff = tradeoff;
    o.config.precondition_hours = hours;
    auto r = RunSeason(o);
    EXPECT_TRUE(r.ok()) << r.status().ToString();
    return r->total;
  };
  const Kpis comfort = run("oracle", 0, 4), thrift = run("oracle", 1, 4);
  for (int sp = 20; sp <= 27; ++sp)
    for (int hours = 0; hours <= 4; ++hours)
      EXPECT_LT(comfort.mean_abs_pmv, run("rbc:" + std::to_string(sp), 0, hours).mean_abs_pmv) << sp << " C, " << hours << " h";
  const Kpis lowest = run(fmt::format("rbc:{:g}", control::ControllerConfig{}.bounds.min_c), 1, 0);
  EXPECT_LE(thrift.energy_kwh, lowest.energy_kwh * 1.005);
}

TEST(SeasonRun, RejectsBadOptions) {
  RunOptions o;
  EXPECT_FALSE(RunSeason(o).ok());
  EXPECT_FALSE(controllers::ParseControllerSpec("rbc:hot").ok());
  EXPECT_FALSE(controllers::ParseControllerSpec("pid").ok());
  EXPECT_FALSE(ParseSeason("spring").ok());
  RunOptions fixed;
  fixed.building = &Athens().building;
  fixed.weather = &Athens().weather;
  fixed.days = 1;
  fixed.controller = *controllers::ParseControllerSpec("rbc:21");
  fixed.occupant.emplace();
  Status s = RunSeason(fixed).status();
  EXPECT_NE(s.message().find("manual path"), std::string::npos) << s.ToString();
  RunOptions far = fixed;
  far.controller = *controllers::ParseControllerSpec("nfq");
  far.config = control::PresetConfig(control::ControllerVariant::kNfq);
  far.occupant->preference = 2;
  s = RunSeason(far).status();
  EXPECT_NE(s.message().find("occupant_preference = 2 outside -1.5..1.5"), std::string::npos) << s.ToString();
}

// Every controller's settings pass the controller's rule, the rule-based ones' too, and the
// controller's period is the simulator's step.
TEST(SeasonRun, RefusesInvalidControllerSettingsForEveryController) {
  for (const char* controller : {"rbc:21", "schedule", "oracle", "nfq"}) {
    RunOptions o;
    o.building = &Athens().building;
    o.weather = &Athens().weather;
    o.days = 1;
    o.controller = *controllers::ParseControllerSpec(controller);
    o.config.tradeoff = std::nan("");
    auto r = RunSeason(o);
    ASSERT_FALSE(r.ok()) << controller;
    EXPECT_NE(r.status().message().find("tradeoff = nan"), std::string::npos) << r.status().message();
    o.config.tradeoff = 0.5;
    o.config.period_s = 300;
    r = RunSeason(o);
    ASSERT_FALSE(r.ok()) << controller;
    EXPECT_NE(r.status().message().find("period_s = 300 but the simulator steps 600 s"), std::string::npos)
        << r.status().message();
  }
}

}  // namespace
}  // namespace plugtherm::sim::experiment
