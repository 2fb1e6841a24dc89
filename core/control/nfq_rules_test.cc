// The rules by which the nfq controller departs from the paper's (controller_config.h): the
// comfort guard and its hold, the prior, decisions every few periods, features and masks.
#include <gtest/gtest.h>

#include "core/control/cycle_fixture_test.h"
#include "core/control/decision_cycle.h"
#include "core/control/training_set.h"

namespace plugtherm::control {
namespace {

Observation At(double indoor_c, double radiant_c) {
  Observation o;
  o.outdoor_c = 5;
  o.solar_w_m2 = 0;
  o.indoor_rh_pct = 45;
  o.indoor_c = indoor_c;
  o.mean_radiant_c = radiant_c;
  o.energy_kwh = 0.1;
  return o;
}

using Cycle = CycleFixture;

ControllerConfig Nfq(double tradeoff) {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  c.tradeoff = tradeoff;
  return c;
}

// The same rules with the network deciding after the prior (the default's network switch on).
ControllerConfig NfqNetwork(double tradeoff) {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfqNetwork);
  c.tradeoff = tradeoff;
  return c;
}

TEST(NfqRules, ThePaperVariantIsTheStructsDefaults) {
  const ControllerConfig paper = PresetConfig(ControllerVariant::kNfqPaper), defaults;
  EXPECT_EQ(paper.network, defaults.network);
  EXPECT_EQ(paper.nfq.gamma, 0.98);
  EXPECT_FALSE(paper.comfort_guard);
  EXPECT_EQ(paper.features, FeatureConfig{});
  EXPECT_TRUE(ValidateControllerConfig(Nfq(0.5)).ok());
}

// Energy only, far too warm (PMV about +1.5): the paper's controller has no terminal yet and
// may do anything; nfq's guard steps down at once, every step, until within the limit.
TEST(NfqRules, TheGuardStepsTowardComfortAtEveryTradeoff) {
  Cycle c(Nfq(1.0));
  c.cycle->SetModel(learning::QModel(Nfq(1.0).network), 1, 0);
  const Observation hot = At(27, 28);
  Decision d = c.Step(hot);
  EXPECT_GT(d.pmv, 0.75);
  EXPECT_EQ(d.source, SetpointSource::kGuard);
  EXPECT_EQ(d.action, Action::kDecrease);
  EXPECT_EQ(c.Step(hot).action, Action::kDecrease);
  // Too cold: up.
  const Decision cold = c.Step(At(17, 15));
  EXPECT_LT(cold.pmv, -0.75);
  EXPECT_EQ(cold.action, Action::kIncrease);
}

// After the guard moved down, neither the policy nor the prior may move back up for the hold.
TEST(NfqRules, AfterTheGuardNoMoveAwayFromComfortDuringTheHold) {
  ControllerConfig cfg = NfqNetwork(1.0);
  cfg.prior_days = 0;                   // the policy decides
  cfg.exploration.initial_epsilon = 1;  // and explores at random, up included
  cfg.exploration.floor = 1;
  cfg.decide_every_periods = 1;
  Cycle c(cfg);
  ASSERT_EQ(c.Step(At(27, 28)).action, Action::kDecrease);
  for (int i = 1; i < cfg.guard_hold_periods; ++i) {
    const Decision d = c.Step(At(23, 23));  // comfortable now
    EXPECT_NE(d.action, Action::kIncrease) << "step " << i;
  }
  bool up = false;
  for (int i = 0; i < 40 && !up; ++i) up = c.Step(At(23, 23)).action == Action::kIncrease;
  EXPECT_TRUE(up) << "after the hold, exploration may move up again";
}

// The first week, the prior walks toward the trade-off's target: comfort (PMV 0) at tr = 0.
TEST(NfqRules, ThePriorWalksTowardComfortInTheFirstDays) {
  Cycle c(Nfq(0.0));
  const Decision cool = c.Step(At(20.5, 20));  // PMV about -0.5: inside the guard, outside the deadband
  EXPECT_GT(cool.pmv, -0.75);
  EXPECT_LT(cool.pmv, -0.15);
  EXPECT_EQ(cool.action, Action::kIncrease);
  EXPECT_EQ(cool.source, SetpointSource::kRule);
  const Decision neutral = c.Step(At(22, 22));
  EXPECT_LT(std::fabs(neutral.pmv), 0.15);
  EXPECT_EQ(neutral.action, Action::kKeep);
}

// After the prior's days, the policy acts only on every decide_every_periods-th period.
TEST(NfqRules, ThePolicyDecidesEveryFewPeriods) {
  ControllerConfig cfg = NfqNetwork(0.5);
  cfg.prior_days = 0;
  cfg.exploration.initial_epsilon = 1;
  cfg.exploration.floor = 1;  // always explore: any allowed move at a decision
  Cycle c(cfg);
  int moves_off_decision = 0, moves_on_decision = 0;
  for (int i = 0; i < 60; ++i) {
    const Decision d = c.Step(At(22.5, 22.5));
    (i % cfg.decide_every_periods == 0 ? moves_on_decision : moves_off_decision) += d.action != Action::kKeep;
  }
  EXPECT_EQ(moves_off_decision, 0);
  EXPECT_GT(moves_on_decision, 5);
}

TEST(NfqRules, FeaturesAreRebuiltFromTheTransition) {
  const ControllerConfig cfg = Nfq(0.5);
  Transition t;
  t.state = {5, 100, 45, 21};
  t.next_state = {5, 120, 45, 21.5};
  t.action = Action::kIncrease;
  t.setpoint_c = 23;
  t.step_time = FromCivil(2021, 1, 4, 9, 30);
  t.next_pmv = 0.1;
  const auto samples = BuildTrainingSet({t}, ReplayCostModel({t}, 0.5), cfg);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].state[4], 22.0f);      // the set-point before the +1
  EXPECT_EQ(samples[0].next_state[4], 23.0f);  // and after
  EXPECT_FLOAT_EQ(samples[0].state[5], 9.5f);
  EXPECT_FLOAT_EQ(samples[0].next_state[5], 9.5f + 600.0f / 3600.0f);
  EXPECT_EQ(samples[0].next_actions, learning::kAllActions);
  t.setpoint_c = cfg.bounds.max_c;
  EXPECT_EQ(BuildTrainingSet({t}, ReplayCostModel({t}, 0.5), cfg)[0].next_actions & (1u << 1), 0u)
      << "no +1 at the upper bound";
}

TEST(NfqRules, TheComfortPenaltyCostsAStepPastTheLimit) {
  const ControllerConfig cfg = Nfq(1.0);
  CostModel cost(1.0);
  cost.Observe(0.1, 0.2);
  cost.Observe(0.3, 0.4);
  EXPECT_DOUBLE_EQ(StepCost(cfg, cost, 0.2, 0.9) - StepCost(cfg, cost, 0.2, 0.5), cfg.comfort_penalty);
  EXPECT_DOUBLE_EQ(StepCost(PresetConfig(ControllerVariant::kNfqPaper), cost, 0.2, 0.9),
                   StepCost(PresetConfig(ControllerVariant::kNfqPaper), cost, 0.2, 0.5));
}

}  // namespace
}  // namespace plugtherm::control
