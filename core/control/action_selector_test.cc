#include "core/control/action_selector.h"

#include <gtest/gtest.h>

namespace plugtherm::control {
namespace {

const LocalSeconds kJan10Noon = FromCivil(2021, 1, 10, 12);
const LocalSeconds kJan1 = FromCivil(2021, 1, 1, 6);

// The default after its rule's days, at a decision period, with the network asked.
ControllerConfig NetworkConfig() {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfqNetwork);
  c.tradeoff = 0;
  return c;
}

SelectorInput At(double pmv, LocalSeconds now = kJan10Noon) {
  SelectorInput in;
  in.pmv = pmv;
  in.setpoint_c = 22;
  in.now = now;
  in.book_empty = false;
  in.book_first_time = kJan1;
  in.state = {5, 0, 40, 21};
  return in;
}

TEST(ActionSelector, GuardActsPastTheLimitAndStartsItsHold) {
  Random rng(1);
  const Selection s = SelectAction(NetworkConfig(), At(-0.9), rng);
  EXPECT_EQ(s.source, SetpointSource::kGuard);
  EXPECT_EQ(s.action, Action::kIncrease);
  EXPECT_TRUE(s.guard_started);
  EXPECT_EQ(s.guard_away, Action::kDecrease);
  EXPECT_GT(s.guard_hold_until, kJan10Noon);
}

TEST(ActionSelector, PaperFailsafeAfterATerminalCost) {
  Random rng(1);
  SelectorInput in = At(0.9);
  in.terminal = true;
  const Selection s = SelectAction(PresetConfig(ControllerVariant::kNfqPaper), in, rng);
  EXPECT_EQ(s.source, SetpointSource::kFailsafe);
  EXPECT_EQ(s.action, Action::kDecrease);
}

TEST(ActionSelector, TheRuleAloneWhileTheBookIsYoung) {
  Random rng(1);
  SelectorInput in = At(-0.4, kJan1 + 3 * 86400);
  in.q = {0.0f, 5.0f, -5.0f};  // the network would decrease
  const Selection s = SelectAction(NetworkConfig(), in, rng);
  EXPECT_EQ(s.source, SetpointSource::kRule);
  EXPECT_EQ(s.action, Action::kIncrease);
}

TEST(ActionSelector, KeepsBetweenTheNetworksDecisions) {
  Random rng(1);
  const Selection s = SelectAction(NetworkConfig(), At(-0.4, kJan10Noon + 600), rng);
  EXPECT_EQ(s.source, SetpointSource::kKeep);
  EXPECT_EQ(s.action, Action::kKeep);
}

TEST(ActionSelector, NetworkDepartsOnlyByMoreThanTheMargin) {
  const ControllerConfig c = NetworkConfig();
  SelectorInput in = At(-0.4);  // the rule increases
  in.q = {0.0f, 0.0f + static_cast<float>(c.switch_margin) / 2, 1.0f};
  Random rng(1);
  Selection s = SelectAction(c, in, rng);
  EXPECT_EQ(s.source, SetpointSource::kNetworkKeptRule);
  EXPECT_EQ(s.action, Action::kIncrease);
  in.q = {0.0f, 1.0f, 1.0f};
  Random rng2(1);
  s = SelectAction(c, in, rng2);
  EXPECT_EQ(s.source, SetpointSource::kNetwork);
  EXPECT_EQ(s.action, Action::kKeep);
  EXPECT_EQ(s.rule_action, Action::kIncrease);
}

TEST(ActionSelector, ExplorationIsNamed) {
  SelectorInput in = At(0.0);
  in.epsilon = 1.0;
  Random rng(1);
  EXPECT_EQ(SelectAction(NetworkConfig(), in, rng).source, SetpointSource::kExploration);
}

TEST(ActionSelector, TheRuleAloneNeverAsksTheNetwork) {
  ControllerConfig c = PresetConfig(ControllerVariant::kPmvRule);
  c.tradeoff = 0;
  SelectorInput in = At(-0.4, kJan1 + 400 * 86400);
  in.q = {0.0f, 5.0f, -5.0f};
  in.epsilon = 1.0;
  Random rng(1);
  const Selection s = SelectAction(c, in, rng);
  EXPECT_EQ(s.source, SetpointSource::kRule);
  EXPECT_EQ(s.action, Action::kIncrease);
}

// The Cyclone DDS probe (C, tests/interop/cyclone_probe.c) checks received sources against its
// own copy of the last one.
static_assert(static_cast<int>(kLastSetpointSource) == 12, "update LAST_SETPOINT_SOURCE in tests/interop/cyclone_probe.c");

// An energy-minded rule aims at the cheap side of comfort: the cold side while the device heats,
// the warm side while it cools, whatever the month (a heat pump that both heats and cools cools
// a sunny room in January; aiming cold there paid twice: BESTEST 900 in Athens, tr = 1, used more
// energy than a fixed 22 C). Without a report, the calendar's side.
TEST(ActionSelector, TheCheapSideIsWhereTheDeviceWorks) {
  ControllerConfig c = PresetConfig(ControllerVariant::kPmvRule);
  c.tradeoff = 1;
  const LocalSeconds july = FromCivil(2021, 7, 10, 12);
  EXPECT_LT(RuleTarget(c, kJan10Noon), 0);
  EXPECT_GT(RuleTarget(c, july), 0);
  EXPECT_GT(RuleTarget(c, kJan10Noon, 0, true), 0) << "cooling in January: the warm side is cheap";
  EXPECT_LT(RuleTarget(c, july, 0, false), 0) << "heating in July: the cold side is cheap";
  EXPECT_EQ(RuleTarget(c, kJan10Noon, 0, false), RuleTarget(c, kJan10Noon));
  c.tradeoff = 0;
  EXPECT_EQ(RuleTarget(c, kJan10Noon, 0, true), 0) << "comfort only aims at neutral either way";
  // The rule moves with it: a room at PMV -0.3 that is being cooled warms up at tr = 1.
  c.tradeoff = 1;
  Random rng(1);
  SelectorInput in = At(-0.3);
  in.book_empty = true;
  in.cooling = true;
  EXPECT_EQ(SelectAction(c, in, rng).action, Action::kIncrease);
  in.cooling = false;
  EXPECT_EQ(SelectAction(c, in, rng).action, Action::kDecrease);
}

TEST(ActionSelector, EverySourceHasAName) {
  for (int v = 0; v <= static_cast<int>(kLastSetpointSource); ++v)
    EXPECT_STRNE(ToString(static_cast<SetpointSource>(v)), "unknown") << v;
}

}  // namespace
}  // namespace plugtherm::control
