#include "core/control/response_model.h"

#include <gtest/gtest.h>

#include "core/control/action_selector.h"
#include "core/control/controller_config.h"
#include "core/util/random.h"

namespace plugtherm::control {
namespace {

// A house whose PMV rises `gain` per degree of move and drifts `morning_drift` an hour-7
// period (the walls warming), with a little noise.
std::vector<Transition> Book(double gain, double morning_drift, int days) {
  std::vector<Transition> book;
  Random rng(7);
  double setpoint = 22, pmv = -0.2;
  int64_t seq = 1;
  for (int d = 0; d < days; ++d) {
    for (int step = 0; step < 90; ++step) {
      Transition t;
      t.zone_id = "z";
      t.seq = seq++;
      t.step_time = FromCivil(2021, 1, 1, 6) + d * 86400 + step * 600;
      const int move = static_cast<int>(rng.Below(3));
      t.action = static_cast<Action>(move);
      const double delta = move == 1 ? 1 : move == 2 ? -1 : 0;
      if (setpoint + delta < 20 || setpoint + delta > 27) t.action = Action::kKeep;
      const double applied = t.action == Action::kKeep ? 0 : delta;
      t.state = {5, 100, 40, static_cast<float>(setpoint)};
      t.pmv = pmv;
      setpoint += applied;
      t.setpoint_c = setpoint;
      const int hour = ToCivil(t.step_time).hour;
      pmv += gain * applied + (hour == 7 ? morning_drift : 0.0) + 0.01 * (rng.Uniform() - 0.5);
      pmv = std::clamp(pmv, -1.0, 1.0);
      t.next_pmv = pmv;
      t.next_state = t.state;
      book.push_back(t);
    }
  }
  return book;
}

TEST(ResponseModel, LearnsTheGainAndTheHoursDrift) {
  const ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  const auto book = Book(0.3, 0.05, 10);
  const ResponseModel m = ResponseModel::Fit(c, book, book.back().seq);
  ASSERT_TRUE(m.trained());
  EXPECT_NEAR(m.gain(), 0.3, 0.03);
  const learning::StateVector s{5, 100, 40, 22};
  const double at7 = m.PredictNextPmv(s, 0.0, 22, Action::kKeep, FromCivil(2021, 1, 20, 7));
  const double at12 = m.PredictNextPmv(s, 0.0, 22, Action::kKeep, FromCivil(2021, 1, 20, 12));
  EXPECT_GT(at7 - at12, 0.03) << "the morning's drift";
}

TEST(ResponseModel, UntrainedOnTooFewSamplesOrANonPositiveGain) {
  const ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  const auto small = Book(0.3, 0, 1);
  EXPECT_FALSE(ResponseModel::Fit(c, small, small.back().seq).trained());
  const auto wrong = Book(-0.2, 0, 10);
  EXPECT_FALSE(ResponseModel::Fit(c, wrong, wrong.back().seq).trained());
}

TEST(ResponseModel, FitsOnlyUpToTheSeqItIsGiven) {
  const ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  auto book = Book(0.3, 0.05, 10);
  const int64_t upto = book[book.size() / 2].seq;
  const ResponseModel a = ResponseModel::Fit(c, book, upto);
  for (size_t i = book.size() / 2 + 1; i < book.size(); ++i) book[i].next_pmv += 1.0;
  const ResponseModel b = ResponseModel::Fit(c, book, upto);
  const learning::StateVector s{5, 100, 40, 22};
  EXPECT_EQ(a.PredictNextPmv(s, 0, 22, Action::kKeep, book[0].step_time),
            b.PredictNextPmv(s, 0, 22, Action::kKeep, book[0].step_time));
  EXPECT_EQ(a.fitted_up_to_seq(), upto);
}

TEST(ResponseModel, TheRuleActsOnThePredictedPmv) {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  c.tradeoff = 0;
  const auto book = Book(0.3, 0.25, 10);  // a strong morning warm-up
  const ResponseModel m = ResponseModel::Fit(c, book, book.back().seq);
  ASSERT_TRUE(m.trained());
  const learning::StateVector s{5, 100, 40, 22};
  const LocalSeconds seven = FromCivil(2021, 1, 20, 7);
  // PMV -0.2 is outside the dead band, so the rule alone warms; the model knows the room is
  // about to warm by itself past the target, so it does not (or cools).
  EXPECT_EQ(RuleMove(c, s, -0.2, 22, seven, learning::kAllActions, nullptr), Action::kIncrease);
  EXPECT_NE(RuleMove(c, s, -0.2, 22, seven, learning::kAllActions, &m), Action::kIncrease);
}

// A house that answers slowly (a move gains less than the margin in one period): inside the dead
// band the tracker keeps, outside it still moves toward the target.
TEST(ResponseModel, TheTrackerIsNotStrandedOutsideTheDeadBand) {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  c.tradeoff = 0;
  ASSERT_GT(c.anticipate_margin, 0.04);
  const auto book = Book(0.04, 0, 10);
  const ResponseModel m = ResponseModel::Fit(c, book, book.back().seq);
  ASSERT_TRUE(m.trained());
  const learning::StateVector s{5, 100, 40, 22};
  const LocalSeconds noon = FromCivil(2021, 1, 20, 12);
  EXPECT_EQ(RuleMove(c, s, -0.1, 22, noon, learning::kAllActions, &m), Action::kKeep);
  EXPECT_EQ(RuleMove(c, s, -0.4, 22, noon, learning::kAllActions, &m), Action::kIncrease);
}

}  // namespace
}  // namespace plugtherm::control
