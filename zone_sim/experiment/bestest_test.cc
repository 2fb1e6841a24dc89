// ASHRAE Standard 140-2020, cases 600 and 900 with 725650TYCST.epw, against the standard's
// acceptance ranges and the span of its reference programs (ranges as published with the
// standard's example results; the 900 and free-float figures as the Modelica Buildings library
// records them, Buildings.ThermalZones.Detailed.Validation.BESTEST).
#include "zone_sim/experiment/bestest.h"

#include <gtest/gtest.h>

#include "zone_sim/weather/epw.h"

namespace plugtherm::sim::experiment {
namespace {

const std::string kData = PLUGTHERM_TEST_DATA_DIR;

class Bestest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto epw = weather::ReadEpw(kData + "/weather/725650TYCST.epw");
    ASSERT_TRUE(epw.ok()) << epw.status().ToString();
    weather_ = new weather::WeatherSeries(std::move(epw).value());
  }
  static void TearDownTestSuite() { delete weather_; }
  static BestestResult Simulate(const std::string& building, bool free_float) {
    auto spec = building::LoadBuildingSpec(kData + "/buildings/" + building);
    EXPECT_TRUE(spec.ok()) << spec.status().ToString();
    return RunBestest(*spec, *weather_, free_float);
  }
  static weather::WeatherSeries* weather_;
};
weather::WeatherSeries* Bestest::weather_ = nullptr;

TEST_F(Bestest, Case600WithinTheAcceptanceRanges) {
  const BestestResult r = Simulate("bestest600.toml", false);
  EXPECT_GE(r.heating_mwh, 3.75);
  EXPECT_LE(r.heating_mwh, 4.98);
  EXPECT_GE(r.cooling_mwh, 5.00);
  EXPECT_LE(r.cooling_mwh, 6.83);
  // The six reference programs span 3.99-4.50 and 5.43-6.16 MWh.
  EXPECT_GE(r.heating_mwh, 3.99);
  EXPECT_LE(r.heating_mwh, 4.50);
  EXPECT_GE(r.cooling_mwh, 5.43);
  EXPECT_LE(r.cooling_mwh, 6.16);
}

TEST_F(Bestest, Case900WithinTheAcceptanceRanges) {
  const BestestResult r = Simulate("bestest900.toml", false);
  EXPECT_GE(r.heating_mwh, 1.04);
  EXPECT_LE(r.heating_mwh, 2.28);
  EXPECT_GE(r.cooling_mwh, 2.35);
  EXPECT_LE(r.cooling_mwh, 2.60);
}

TEST_F(Bestest, MassDampsTheFreeFloatSwing) {
  const BestestResult light = Simulate("bestest600.toml", true);
  const BestestResult heavy = Simulate("bestest900.toml", true);
  // Reference programs: 600FF minimum -13.8..-9.9 C; 900FF maximum 43.3..46.0 C.
  EXPECT_GE(light.t_min_c, -13.8);
  EXPECT_LE(light.t_min_c, -9.9);
  EXPECT_GE(heavy.t_max_c, 43.3);
  EXPECT_LE(heavy.t_max_c, 46.0);
  EXPECT_LT(heavy.t_max_c - heavy.t_min_c, light.t_max_c - light.t_min_c);
}

}  // namespace
}  // namespace plugtherm::sim::experiment
