#include "core/control/occupant_preference.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

#include "core/control/cycle_fixture_test.h"
#include "core/storage/transitions_book.h"

namespace plugtherm::control {
namespace {

Transition At(int64_t seq, double setpoint_c, double pmv, bool manual) {
  Transition t;
  t.zone_id = "z1";
  t.seq = seq;
  t.step_time = FromCivil(2021, 1, 4, 9, 0) + seq * 600;  // winter: the target is on the cool side
  t.setpoint_c = setpoint_c;
  t.pmv = pmv;
  t.next_pmv = pmv;
  t.manual = manual;
  t.source = manual ? SetpointSource::kManual : SetpointSource::kRule;
  return t;
}

ControllerConfig ComfortOnly() {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  c.tradeoff = 0;  // the rule's own target is PMV 0
  return c;
}

TEST(OccupantPreference, APersonsChangesNearTheTargetMoveIt) {
  const ControllerConfig c = ComfortOnly();
  std::vector<Transition> ts = {At(1, 22, -0.2, false), At(2, 23, -0.2, true)};  // raised near the target
  EXPECT_DOUBLE_EQ(LearnedPreference(c, ts), kPreferenceStep);
  ts.push_back(At(3, 23, -0.1, true));  // the same target held: no new change
  EXPECT_DOUBLE_EQ(LearnedPreference(c, ts), kPreferenceStep);
  ts.push_back(At(4, 23, -1.0, false));
  ts.push_back(At(5, 25, -1.0, true));  // a cold morning far below the target: not about the target
  EXPECT_DOUBLE_EQ(LearnedPreference(c, ts), kPreferenceStep);
  ts.push_back(At(6, 22, 0.3, true));  // lowered near it: back
  EXPECT_NEAR(LearnedPreference(c, ts), 0.0, 1e-12);
  ControllerConfig off = c;
  off.learn_preference = false;
  ts.push_back(At(7, 23, 0.0, true));
  EXPECT_EQ(LearnedPreference(off, ts), 0.0);
}

TEST(OccupantPreference, StopsAtTheComfortZonesEdge) {
  const ControllerConfig c = ComfortOnly();
  std::vector<Transition> ts = {At(1, 20, 0, false)};
  double target = 0;
  for (int i = 0; i < 20; ++i) {
    ts.push_back(At(2 + 2 * i, 21, target, true));  // always raised, always at the target
    ts.push_back(At(3 + 2 * i, 20, target, false));
    target = LearnedPreference(c, ts);
  }
  EXPECT_DOUBLE_EQ(target, kPreferenceLimit);
}

// Learnt from the book, so a restarted cycle on the same book has the same preference, and a
// manual change is learnt at once.
TEST(OccupantPreference, ARestartKeepsWhatItLearnt) {
  const std::string path = (std::filesystem::temp_directory_path() / ("plugtherm_pref_" + std::to_string(getpid()) + ".sqlite")).string();
  std::filesystem::remove(path);
  ControllerConfig c = ComfortOnly();
  Observation cool{5, 0, 40, 21.0, 21.0, 0};  // about PMV -0.4 at 21 C: near the comfort-only target
  double learnt = 0;
  {
    auto book = storage::TransitionsBook::Open(path);
    ASSERT_TRUE(book.ok());
    CycleFixture f(c, book->get());
    f.Step(cool);
    f.cycle->StepManual(cool, f.cycle->setpoint_c() + 1);
    f.clock.Advance(600);
    f.Step(cool);  // closes the manual transition
    learnt = f.cycle->preference();
  }
  EXPECT_DOUBLE_EQ(learnt, kPreferenceStep);
  auto book = storage::TransitionsBook::Open(path);
  ASSERT_TRUE(book.ok());
  CycleFixture restarted(c, book->get());
  EXPECT_DOUBLE_EQ(restarted.cycle->preference(), learnt);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace plugtherm::control
