#include "zone_sim/weather/summer_months.h"

#include <cmath>
#include <gtest/gtest.h>

#include "core/control/comfort_assumptions.h"

namespace plugtherm::sim::weather {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A year of hours whose temperature peaks at `peak` (a month number, 7.5: between July and August).
EpwFile YearPeakingAt(double peak) {
  EpwFile f;
  for (int m = 1; m <= 12; ++m)
    for (int h = 0; h < 24 * 30; ++h) {
      EpwHour e;
      e.month = m;
      e.dry_bulb_c = 15 + 10 * std::cos(2 * kPi * (m - peak) / 12.0);
      f.hours.push_back(e);
    }
  return f;
}

TEST(SummerMonths, TheNorthsWarmHalfIsMayToOctober) {
  EXPECT_EQ(WarmestHalfYear(YearPeakingAt(7.5)), (SummerMonths{5, 10}));  // Athens, Denver, Chicago
  EXPECT_EQ(WarmestHalfYear(YearPeakingAt(6.5)), (SummerMonths{4, 9}));   // an earlier summer
}

// In the south the warm half wraps the year end, and the controllers' rule wraps with it.
TEST(SummerMonths, TheSouthsSummerWrapsTheYearEnd) {
  const SummerMonths south = WarmestHalfYear(YearPeakingAt(1.5));  // Sydney, Cape Town, Santiago
  EXPECT_EQ(south, (SummerMonths{11, 4}));
  control::ComfortAssumptions c;
  c.summer_first_month = south.first;
  c.summer_last_month = south.last;
  for (int m : {11, 12, 1, 2, 3, 4}) EXPECT_TRUE(c.IsSummer(m)) << m;
  for (int m : {5, 6, 7, 8, 9, 10}) EXPECT_FALSE(c.IsSummer(m)) << m;
  EXPECT_EQ(c.ClothingFor(1), c.clothing_summer_clo);
  EXPECT_EQ(c.ClothingFor(7), c.clothing_winter_clo);
}

}  // namespace
}  // namespace plugtherm::sim::weather
