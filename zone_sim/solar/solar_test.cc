#include "zone_sim/solar/solar.h"

#include <cmath>
#include <gtest/gtest.h>

namespace plugtherm::sim::solar {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Local standard time of solar noon at longitude lon in time zone tz, ignoring the equation of
// time (a few minutes), in seconds of the day.
int64_t RoughSolarNoon(double lon, double tz) { return static_cast<int64_t>((12.0 - (lon - 15.0 * tz) / 15.0) * 3600); }

TEST(Sun, SummerSolsticeNoonAltitude) {
  // 21 June (day 172), Athens 37.9 N 23.73 E UTC+2: zenith at noon = latitude - 23.44.
  const int64_t t = 171LL * 86400 + RoughSolarNoon(23.73, 2);
  double best = -1;
  for (int64_t dt = -1800; dt <= 1800; dt += 60) best = std::max(best, SunAt(t + dt, 37.9, 23.73, 2).cos_zenith);
  EXPECT_NEAR(std::acos(best) / kDeg, 37.9 - 23.44, 0.3);
}

TEST(Sun, WinterSolsticeNoonIsDueSouth) {
  const int64_t t = 354LL * 86400 + RoughSolarNoon(-104.65, -7);
  double best = -1, azimuth = 0;
  for (int64_t dt = -1800; dt <= 1800; dt += 30) {
    const SunPosition s = SunAt(t + dt, 39.83, -104.65, -7);
    if (s.cos_zenith > best) { best = s.cos_zenith; azimuth = s.azimuth_deg; }
  }
  EXPECT_NEAR(std::acos(best) / kDeg, 39.83 + 23.44, 0.3);
  EXPECT_NEAR(azimuth, 180.0, 2.0);
}

TEST(Sun, MorningSunIsInTheEastAndNightBelowHorizon) {
  const SunPosition morning = SunAt(171LL * 86400 + 7 * 3600, 37.9, 23.73, 2);
  EXPECT_GT(morning.cos_zenith, 0);
  EXPECT_GT(morning.azimuth_deg, 45);
  EXPECT_LT(morning.azimuth_deg, 110);
  EXPECT_LT(SunAt(171LL * 86400 + 1 * 3600, 37.9, 23.73, 2).cos_zenith, 0);
}

TEST(Irradiance, HorizontalSurfaceGetsGlobalHorizontal) {
  const SunPosition sun = SunAt(171LL * 86400 + 12 * 3600, 37.9, 23.73, 2);
  const double dni = 800, dhi = 120, ghi = dni * sun.cos_zenith + dhi;
  const SurfaceIrradiance r = IrradianceOn(Surface{0, 180}, sun, ghi, dni, dhi, 0.2);
  EXPECT_NEAR(r.total(), ghi, 1e-6);
  EXPECT_NEAR(r.ground_w_m2, 0, 1e-9);
}

TEST(Irradiance, NorthWallSeesNoBeamAtWinterNoon) {
  const SunPosition sun = SunAt(354LL * 86400 + 12 * 3600, 37.9, 23.73, 2);
  const SurfaceIrradiance north = IrradianceOn(Surface{90, 0}, sun, 400, 600, 100, 0.2);
  const SurfaceIrradiance south = IrradianceOn(Surface{90, 180}, sun, 400, 600, 100, 0.2);
  EXPECT_EQ(north.beam_w_m2, 0);
  EXPECT_GT(south.beam_w_m2, 400);  // low winter sun on a south facade
  EXPECT_NEAR(north.ground_w_m2, 0.2 * 400 / 2, 1e-9);
}

}  // namespace
}  // namespace plugtherm::sim::solar
