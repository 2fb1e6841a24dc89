#include "core/control/warm_up.h"

#include <gtest/gtest.h>

namespace plugtherm::control {
namespace {

ControllerConfig Learning() {
  ControllerConfig c = PresetConfig(ControllerVariant::kNfq);
  c.tradeoff = 0;  // the rule's target is PMV 0
  c.precondition_hours = 4;
  c.learn_warm_up = true;
  return c;
}

// A January morning's first hour (06:00-06:50, six steps) at `pmv`, and an hour later at 0.
void Morning(std::vector<Transition>& book, int day, double pmv) {
  for (int i = 0; i < 12; ++i) {
    Transition t;
    t.seq = static_cast<int64_t>(book.size()) + 1;
    t.step_time = FromCivil(2021, 1, day, 6, 0) + i * 600;
    t.pmv = i < 6 ? pmv : 0.0;
    t.setpoint_c = 21;
    book.push_back(t);
  }
}

TEST(WarmUpLead, StartsEarlierAfterColdArrivalsAndLaterAfterWarmOnes) {
  const ControllerConfig c = Learning();
  std::vector<Transition> book;
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 6), 2 * 3600) << "half the hours for an empty book";
  for (int day = 4; day < 7; ++day) Morning(book, day, -0.6);  // short of PMV 0 by more than the dead band
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 6), 2 * 3600 + 3 * kWarmUpLeadStepS);
  for (int day = 7; day < 12; ++day) Morning(book, day, -0.6);
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 6), 4 * 3600) << "at most precondition_hours";
  Morning(book, 12, -0.1);  // within the dead band: kept
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 6), 4 * 3600);
  for (int day = 13; day < 15; ++day) Morning(book, day, 0.3);  // past the target: later
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 6), 3 * 3600);
  // The occupants' preference moves the target: -0.1 is short of a preferred +0.2.
  Morning(book, 15, -0.1);
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0.2, 6), WarmUpLeadSeconds(c, book, 0, 6) + kWarmUpLeadStepS);
}

TEST(WarmUpLead, InTheCoolingMonthsArrivingWarmIsShort) {
  const ControllerConfig c = Learning();
  std::vector<Transition> book;
  for (int i = 0; i < 6; ++i) {
    Transition t;
    t.step_time = FromCivil(2021, 7, 5, 6, 0) + i * 600;
    t.pmv = 0.6;
    book.push_back(t);
  }
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 6), 2 * 3600 + kWarmUpLeadStepS);
}

// Mornings and evenings learn apart: three cold 06:00 arrivals lengthen the morning's lead only.
TEST(WarmUpLead, EachStartHourLearnsItsOwn) {
  ControllerConfig c = Learning();
  c.occupancy = *WeekSchedule::Parse("daily 06-09 17-23");
  std::vector<Transition> book;
  for (int day = 4; day < 7; ++day) Morning(book, day, -0.6);
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 6), 2 * 3600 + 3 * kWarmUpLeadStepS);
  EXPECT_EQ(WarmUpLeadSeconds(c, book, 0, 17), 2 * 3600);
  const LocalSeconds day = FromCivil(2021, 1, 7);
  EXPECT_TRUE(InWarmUp(c, book, 0, day + 2 * 3600 + 30 * 60)) << "03:30, within 3.5 h of 06:00";
  EXPECT_FALSE(InWarmUp(c, book, 0, day + 2 * 3600 + 20 * 60)) << "03:20: earlier than the lead";
  EXPECT_FALSE(InWarmUp(c, book, 0, day + 14 * 3600 + 50 * 60)) << "14:50: more than 2 h before 17:00";
  EXPECT_TRUE(InWarmUp(c, book, 0, day + 15 * 3600));
  EXPECT_FALSE(InWarmUp(c, book, 0, day + 17 * 3600)) << "occupied is not warm-up";
  EXPECT_FALSE(InWarmUp(c, book, 0, day + 1 * 3600)) << "beyond precondition_hours";
  c.learn_warm_up = false;
  EXPECT_TRUE(InWarmUp(c, book, 0, day + 2 * 3600)) << "without learning, all precondition_hours";
}

}  // namespace
}  // namespace plugtherm::control
