#include "core/control/reversal_hold.h"

#include <gtest/gtest.h>

#include "core/control/action_selector.h"

namespace plugtherm::control {
namespace {

ControllerConfig Holding() {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  c.reversal_hold_periods = 15;
  return c;
}

const LocalSeconds kStart = FromCivil(2021, 1, 4, 8, 0);

// One 10-minute step per action from kStart, folded in; `manual_at` marks one as a person's.
MoveMemory Steps(std::initializer_list<Action> actions, int manual_at = -1) {
  MoveMemory m;
  int i = 0;
  for (Action a : actions) {
    Transition t;
    t.seq = i + 1;
    t.step_time = kStart + static_cast<int64_t>(i) * 600;
    t.action = a;
    t.manual = i == manual_at;
    RememberMove(m, t);
    ++i;
  }
  return m;
}

constexpr Action kUp = Action::kIncrease, kDown = Action::kDecrease, kKeep = Action::kKeep;

TEST(ReversalHold, TheFirstReversalIsFreeTheNextWaits) {
  const ControllerConfig c = Holding();
  auto book = Steps({kUp, kUp, kKeep});
  EXPECT_EQ(ReversalHoldAt(c, book, kStart + 1800).away, kKeep) << "no reversal yet: going down is free";
  book = Steps({kUp, kUp, kDown, kKeep});  // the reversal at step 2
  const ReversalHold h = ReversalHoldAt(c, book, kStart + 2400);
  EXPECT_EQ(h.away, kUp) << "going back up would reverse again";
  EXPECT_EQ(h.until, kStart + 1200 + 15 * 600);
  EXPECT_EQ(ReversalHoldAt(c, book, kStart + 1200 + 15 * 600).away, kKeep) << "over once the hold has passed";
}

TEST(ReversalHold, FollowsTheNewestMoveAndItsNewestReversal) {
  const ControllerConfig c = Holding();
  // Up, down (a reversal), down again: still no going up until 15 periods after the reversal.
  auto book = Steps({kUp, kDown, kDown});
  ReversalHold h = ReversalHoldAt(c, book, kStart + 1800);
  EXPECT_EQ(h.away, kUp);
  EXPECT_EQ(h.until, kStart + 600 + 15 * 600);
  // A manual change is not a move of the policy's.
  EXPECT_EQ(ReversalHoldAt(c, Steps({kUp, kDown}, 1), kStart + 1200).away, kKeep);
}

TEST(ReversalHold, OffAtZeroPeriods) {
  ControllerConfig c = Holding();
  c.reversal_hold_periods = 0;
  EXPECT_EQ(ReversalHoldAt(c, Steps({kUp, kDown}), kStart + 1200).away, kKeep);
}

// The selector: a held move is not taken by the rule, but the guard past the limit still acts.
TEST(ReversalHold, HoldsTheRuleButNotTheGuard) {
  ControllerConfig c = Holding();
  c.prior_days = 3650;  // the rule decides
  c.tradeoff = 0;
  SelectorInput in;
  in.now = kStart + 1800;
  in.book_empty = false;
  in.book_first_time = kStart;
  in.setpoint_c = 22;
  in.pmv = -0.5;  // cold: the rule would go up
  in.reversal_hold_until = in.now + 600;
  in.reversal_away = kUp;
  Random rng(1);
  EXPECT_EQ(SelectAction(c, in, rng).action, kKeep);
  in.reversal_hold_until = in.now;
  EXPECT_EQ(SelectAction(c, in, rng).action, kUp) << "the hold over";
  in.reversal_hold_until = in.now + 600;
  in.pmv = -0.9;  // past the limit: the guard
  const Selection s = SelectAction(c, in, rng);
  EXPECT_EQ(s.action, kUp);
  EXPECT_EQ(s.source, SetpointSource::kGuard);
}

// Near the limit (within guard_band of it) a reversal toward comfort is not held: held, it
// would wait for the guard, past the limit.
TEST(ReversalHold, ReleasesAReversalTowardComfortNearTheLimit) {
  ControllerConfig c = Holding();
  c.prior_days = 3650;
  c.tradeoff = 0;
  ASSERT_GT(c.guard_band, 0);
  SelectorInput in;
  in.now = kStart + 1800;
  in.book_empty = false;
  in.book_first_time = kStart;
  in.setpoint_c = 22;
  in.reversal_hold_until = in.now + 600;
  in.reversal_away = kDown;
  Random rng(1);
  in.pmv = 0.5;  // warm, outside the band: the rule's way down is held
  EXPECT_EQ(SelectAction(c, in, rng).action, kKeep);
  in.pmv = c.comfort_limit - c.guard_band / 2;  // in the band, not yet past the limit
  const Selection s = SelectAction(c, in, rng);
  EXPECT_EQ(s.action, kDown);
  EXPECT_EQ(s.source, SetpointSource::kRule);
  in.reversal_away = kUp;  // the cold side alike
  in.pmv = -(c.comfort_limit - c.guard_band / 2);
  EXPECT_EQ(SelectAction(c, in, rng).action, kUp);
}

}  // namespace
}  // namespace plugtherm::control
