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
  EXPECT_NE(ValidateChangeoverOptions(o).message().find("memory_s"), std::string::npos);
  o = {};
  o.comfort_pmv = NAN;
  EXPECT_NE(ValidateChangeoverOptions(o).message().find("comfort_pmv"), std::string::npos);
}

}  // namespace
}  // namespace plugtherm::control
