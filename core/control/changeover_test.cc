#include "core/control/changeover.h"

#include <cmath>
#include <gtest/gtest.h>

namespace plugtherm::control {
namespace {

constexpr int64_t kStep = 600;
constexpr int64_t kHour = 3600;

// A room heated (or cooled) to 22 C.
struct Room {
  bool occupied = true;
  std::optional<double> pmv = 0.0;
  std::optional<bool> ran_cooling;  // idle
  double running_s = 0;
  double indoor_c = 22;
  double setpoint_c = 22;
};

// Steps [from, until) of the same room.
void Hold(Changeover& c, int64_t from, int64_t until, const Room& room) {
  for (int64_t t = from; t < until; t += kStep) {
    ChangeoverReading r;
    r.time = t;
    r.indoor_c = room.indoor_c;
    r.occupied = room.occupied;
    r.pmv = room.pmv;
    r.ran_cooling = room.ran_cooling;
    r.running_s = room.running_s;
    r.setpoint_c = room.setpoint_c;
    c.Observe(r);
  }
}

const Room kHeating{true, -0.2, false, 600, 21, 22};
const Room kWarmIdle{true, 1.0, std::nullopt, 0, 25, 22};  // the sun took it 3 K past the set-point

TEST(Changeover, StartsOnTheSideThatWorksAgainstTheWeather) {
  EXPECT_FALSE(Changeover({}, 21, 5).cooling());
  EXPECT_TRUE(Changeover({}, 21, 28).cooling()) << "a southern January";
  EXPECT_FALSE(Changeover({}, 21, NAN).cooling()) << "no outdoor reading yet: heat";
}

// A morning's hour of heating, then an afternoon too warm with the heat pump idle: the warmth
// has to outweigh the heating before the mode turns.
TEST(Changeover, TurnsToCoolingWhenIdleWarmthOutweighsTheHeating) {
  Changeover c({}, 21, 10);
  Hold(c, 0, kHour, kHeating);
  Hold(c, kHour, 2 * kHour, kWarmIdle);
  EXPECT_FALSE(c.cooling()) << "an hour of warmth against an hour of heating";
  Hold(c, 2 * kHour, 9 * kHour, kWarmIdle);
  EXPECT_TRUE(c.cooling());
  EXPECT_EQ(c.changes(), 1);
}

// Warmth the device made, or nobody felt, is no evidence.
TEST(Changeover, OnlyWarmthTheWeatherMadeWhileSomeoneIsInCounts) {
  Room heated_high = kWarmIdle;  // heated to 25 C, now idle at it
  heated_high.setpoint_c = 25;
  Room heating_on = kWarmIdle;  // still heating
  heating_on.ran_cooling = false;
  heating_on.running_s = 60;
  Room empty = kWarmIdle;
  empty.occupied = false;
  Room comfortable = kWarmIdle;
  comfortable.pmv = 0.4;
  for (const Room& room : {heated_high, heating_on, empty, comfortable}) {
    Changeover c({}, 21, 10);
    Hold(c, 0, 10 * 24 * kHour, room);
    EXPECT_FALSE(c.cooling());
    EXPECT_EQ(c.changes(), 0);
  }
}

// A fresh side is kept for min_dwell_s, however cold the next hour is.
TEST(Changeover, KeepsAFreshSideForItsDwell) {
  Changeover c({}, 21, 10);
  Hold(c, 0, 2 * kHour, kWarmIdle);
  ASSERT_TRUE(c.cooling());
  const Room cold_idle{true, -1.0, std::nullopt, 0, 19, 22};
  Hold(c, 2 * kHour, 4 * kHour, cold_idle);
  EXPECT_TRUE(c.cooling()) << "within its 4 h";
  Hold(c, 4 * kHour, 8 * kHour, cold_idle);
  EXPECT_FALSE(c.cooling());
  EXPECT_EQ(c.changes(), 2);
}

// One reading after an outage counts as max_gap_s, not as the whole gap; a PMV that is not a
// number is no evidence (and does not poison what came before).
TEST(Changeover, ALateOrBrokenReadingDoesNotTurnItAlone) {
  Changeover c({}, 21, 10);
  Hold(c, 0, kStep, kWarmIdle);
  Room heating_long = kHeating;
  heating_long.running_s = 1200;  // the evidence for heating outweighs one capped gap
  Hold(c, kStep, 2 * kStep, heating_long);
  Room nan_pmv = kWarmIdle;
  nan_pmv.pmv = NAN;
  Hold(c, 2 * kStep, 3 * kStep, nan_pmv);
  Hold(c, 10 * kHour, 10 * kHour + kStep, kWarmIdle);  // ten hours late
  EXPECT_FALSE(c.cooling());
  Hold(c, 10 * kHour + kStep, 14 * kHour, kWarmIdle);
  EXPECT_TRUE(c.cooling()) << "the evidence still counts";
}

TEST(Changeover, HeatsAtOnceNearTheFrostLimit) {
  Changeover c({}, 21, 28);
  ASSERT_TRUE(c.cooling());
  Room freezing{false, std::nullopt, std::nullopt, 0, 8.5, 26};
  Hold(c, 0, kStep, freezing);
  EXPECT_FALSE(c.cooling());
}

TEST(Changeover, RefusesOptionsByName) {
  EXPECT_TRUE(ValidateChangeoverOptions({}).ok());
  ChangeoverOptions o;
  o.memory_s = 60;
  EXPECT_NE(ValidateChangeoverOptions(o).message().find("changeover_memory_s"), std::string::npos);
  o = {};
  o.comfort_pmv = NAN;
  EXPECT_NE(ValidateChangeoverOptions(o).message().find("comfort_pmv"), std::string::npos);
}

// An agent restarted mid-afternoon resumes the evidence it had: it turns at the same step as
// one that never stopped, where a changeover started afresh on the same side turns later.
TEST(Changeover, ResumedEvidenceTurnsWhereAnUnbrokenOneDoes) {
  ChangeoverOptions o;
  o.evidence_s = 3000;  // five warm idle steps
  Changeover unbroken(o, false);
  Hold(unbroken, 0, 3 * kStep, kWarmIdle);
  ASSERT_FALSE(unbroken.cooling());
  const ChangeoverEvidence saved = unbroken.evidence();
  ASSERT_TRUE(ValidateChangeoverEvidence(saved).ok());
  ASSERT_GT(saved.far_s, 0);
  Changeover resumed(o, saved), afresh(o, saved.cooling);
  int64_t turned_at = -1;
  for (int64_t t = 3 * kStep; t < 12 * kStep && turned_at < 0; t += kStep) {
    Hold(unbroken, t, t + kStep, kWarmIdle);
    Hold(resumed, t, t + kStep, kWarmIdle);
    Hold(afresh, t, t + kStep, kWarmIdle);
    ASSERT_EQ(resumed.cooling(), unbroken.cooling()) << "at " << t;
    if (unbroken.cooling()) turned_at = t;
  }
  ASSERT_GT(turned_at, 0) << "the warm afternoon never turned it";
  EXPECT_FALSE(afresh.cooling()) << "without the evidence it had, the mode turns later";
  EXPECT_EQ(resumed.evidence().changes, 1);
  EXPECT_EQ(resumed.evidence().changed_at, unbroken.evidence().changed_at);
}

// A side kept since a change resumes its dwell: warmth inside min_dwell_s does not turn it
// back, and the count of changes carries over.
TEST(Changeover, ResumedEvidenceKeepsTheDwellAndTheCount) {
  Changeover c({}, 21, 10);
  Hold(c, 0, kHour, kHeating);
  Hold(c, kHour, 9 * kHour, kWarmIdle);
  ASSERT_TRUE(c.cooling());
  const ChangeoverEvidence saved = c.evidence();
  ASSERT_EQ(saved.changes, 1);
  ASSERT_TRUE(saved.changed_at.has_value());
  Changeover resumed({}, saved);
  const Room cool_idle{true, -1.0, std::nullopt, 0, 19, 23};  // cold, the cooling idle
  Hold(resumed, *saved.last_time + kStep, *saved.changed_at + 3 * kHour, cool_idle);
  EXPECT_TRUE(resumed.cooling()) << "turned back inside the 4 h dwell";
  EXPECT_EQ(resumed.changes(), 1);
  Hold(resumed, *saved.changed_at + 3 * kHour, *saved.changed_at + 12 * kHour, cool_idle);
  EXPECT_FALSE(resumed.cooling()) << "past the dwell the cold turns it back";
  EXPECT_EQ(resumed.changes(), 2);
}

// A clock set back an hour after a change (a DST change): the evidence it leaves stays one a
// restart can resume.
TEST(Changeover, AClockSetBackLeavesEvidenceThatResumes) {
  Changeover c({}, 21, 10);
  Hold(c, 0, kHour, kHeating);
  Hold(c, kHour, 9 * kHour, kWarmIdle);
  ASSERT_EQ(c.changes(), 1);
  const int64_t changed = *c.evidence().changed_at;
  Hold(c, changed - kHour, changed, kWarmIdle);
  EXPECT_TRUE(ValidateChangeoverEvidence(c.evidence()).ok()) << ValidateChangeoverEvidence(c.evidence()).message();
}

TEST(Changeover, RefusesEvidenceNoChangeoverGathers) {
  ChangeoverEvidence e;
  e.far_s = NAN;
  EXPECT_NE(ValidateChangeoverEvidence(e).message().find("far_s"), std::string::npos);
  e = {};
  e.current_s = -1;
  EXPECT_NE(ValidateChangeoverEvidence(e).message().find("current_s"), std::string::npos);
  e = {};
  e.changes = -2;
  EXPECT_NE(ValidateChangeoverEvidence(e).message().find("changes"), std::string::npos);
  e = {};
  e.last_time = 1000;
  e.changed_at = 2000;
  EXPECT_NE(ValidateChangeoverEvidence(e).message().find("changed_at"), std::string::npos);
  e.changed_at = 1000;
  EXPECT_TRUE(ValidateChangeoverEvidence(e).ok());
  e.last_time = -5;
  EXPECT_NE(ValidateChangeoverEvidence(e).message().find("last_time"), std::string::npos);
  e = {};
  e.changed_at = 10;
  EXPECT_NE(ValidateChangeoverEvidence(e).message().find("without a reading"), std::string::npos);
}

}  // namespace
}  // namespace plugtherm::control
