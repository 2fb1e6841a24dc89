// The controller learns on a small thermal model (zone_sim/toy): in the fourth simulated week of
// winter, after three weeks of learning, it saves energy at tr = 1 and beats the fixed
// set-points' mean comfort at tr = 0. The fixed set-points are scored over the same week.
#include <gtest/gtest.h>

#include "zone_sim/toy/toy_experiment.h"

namespace plugtherm::sim::toy {
namespace {

constexpr int kDays = 28;
constexpr int kScoredDays = 7;

ToyKpis RunFixed(double setpoint) {
  ToyRunOptions o;
  o.days = kDays;
  o.score_last_days = kScoredDays;
  o.fixed_setpoint_c = setpoint;
  auto k = RunToyExperiment(o);
  EXPECT_TRUE(k.ok()) << k.status().ToString();
  return k.ok() ? *k : ToyKpis{};
}

ToyKpis RunLearning(double tradeoff, uint64_t seed) {
  ToyRunOptions o;
  o.days = kDays;
  o.score_last_days = kScoredDays;
  o.controller.tradeoff = tradeoff;
  o.controller.seed = seed;
  auto k = RunToyExperiment(o);
  // A controller that did not start has no KPIs to pass a threshold with.
  EXPECT_TRUE(k.ok()) << k.status().ToString();
  return k.ok() ? *k : ToyKpis{};
}

TEST(ControllerLearns, EnergyModeUsesClearlyLessThanFixed24WhileStayingComfortable) {
  const ToyKpis fixed24 = RunFixed(24);
  const ToyKpis learned = RunLearning(1.0, 1);
  EXPECT_EQ(learned.seed, 1u);
  EXPECT_LT(learned.energy_kwh, 0.8 * fixed24.energy_kwh)
      << "learned " << learned.energy_kwh << " kWh vs fixed 24 C " << fixed24.energy_kwh;
  EXPECT_LT(learned.frac_abs_pmv_gt_0_75, 0.2) << "share of occupied steps with |PMV| > 0.75";
  EXPECT_GT(learned.retrains, kDays - 1);
}

TEST(ControllerLearns, ComfortModeBeatsTheMeanOfFixedSetpoints) {
  double mean_rbc = 0;
  for (int sp = 20; sp <= 27; ++sp) mean_rbc += RunFixed(sp).mean_abs_pmv / 8.0;
  const ToyKpis learned = RunLearning(0.0, 1);
  EXPECT_GT(learned.retrains, kDays - 1);
  EXPECT_LT(learned.mean_abs_pmv, 0.8 * mean_rbc) << "learned " << learned.mean_abs_pmv << " vs RBC mean " << mean_rbc;
}

TEST(ControllerLearns, RunsAreDeterministic) {
  const ToyKpis a = RunLearning(0.5, 3), b = RunLearning(0.5, 3);
  EXPECT_EQ(a.energy_kwh, b.energy_kwh);
  EXPECT_EQ(a.mean_abs_pmv, b.mean_abs_pmv);
  EXPECT_EQ(a.retrains, b.retrains);
}

}  // namespace
}  // namespace plugtherm::sim::toy
