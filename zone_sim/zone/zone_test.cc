#include "zone_sim/zone/zone.h"

#include <gtest/gtest.h>

#include "zone_sim/zone/psychrometrics.h"

namespace plugtherm::sim::zone {
namespace {

building::BuildingSpec Office() {
  auto s = building::LoadBuildingSpec(std::string(PLUGTHERM_TEST_DATA_DIR) + "/buildings/athens_office.toml");
  EXPECT_TRUE(s.ok()) << s.status().ToString();
  return *s;
}

DriverStep Outdoor(double t_c, double rh_pct) {
  DriverStep d{};
  d.outdoor_c = t_c;
  d.pressure_pa = 101325;
  d.outdoor_rh_pct = rh_pct;
  d.outdoor_humidity_ratio = HumidityRatioAtRh(rh_pct, t_c, 101325);
  return d;
}

TEST(Zone, OccupantsRaiseHumidity) {
  const building::BuildingSpec spec = Office();
  Zone empty(spec, 22), busy(spec, 22);
  const DriverStep d = Outdoor(18, 50);  // heating: the coil is off
  for (int i = 0; i < 36; ++i) {
    empty.Step(d, 600, HvacCommand::Setpoint(22), 0);
    busy.Step(d, 600, HvacCommand::Setpoint(22), 3);
  }
  // Outdoor air at 18 C, 50 % warmed to 22 C: about 39 % RH.
  EXPECT_NEAR(empty.relative_humidity_pct(), 100 * SaturationPressurePa(18) * 0.5 / SaturationPressurePa(22), 1.0);
  // 3 x 66 g/h into 0.7 ach x 108 kg of air: about +2.6 g/kg, +15 % RH at 22 C.
  EXPECT_GT(busy.relative_humidity_pct(), empty.relative_humidity_pct() + 12);
}

TEST(Zone, CoilDehumidifiesWhileCooling) {
  const building::BuildingSpec spec = Office();
  Zone z(spec, 30);
  const DriverStep humid = Outdoor(32, 70);
  ZoneStepResult r{};
  for (int i = 0; i < 36; ++i) r = z.Step(humid, 600, HvacCommand::Setpoint(25), 2);
  EXPECT_NEAR(r.air_c, 25, 0.01);
  EXPECT_LE(r.relative_humidity_pct, spec.dehumidify_above_rh_pct + 1e-6);
  EXPECT_GT(r.latent_w, 0);
  EXPECT_GT(r.electricity_kwh, 0);
}

TEST(Zone, SeasonalModeNeverCoolsInWinter) {
  const building::BuildingSpec spec = Office();
  Zone z(spec, 26);
  z.set_mode(HvacMode::kHeatingOnly);
  const ZoneStepResult r = z.Step(Outdoor(20, 50), 600, HvacCommand::Setpoint(20), 0);
  EXPECT_EQ(r.cooling_w, 0);
  EXPECT_GT(r.air_c, 20.5);
}

TEST(Zone, ElectricityIsHeatOverCop) {
  const building::BuildingSpec spec = Office();
  Zone z(spec, 15);
  const DriverStep cold = Outdoor(5, 60);
  const ZoneStepResult r = z.Step(cold, 600, HvacCommand::Setpoint(21), 0);
  EXPECT_NEAR(r.electricity_kwh, r.heating_w / spec.hvac.HeatingCop(5) * 600 / 3.6e6, 1e-12);
}

}  // namespace
}  // namespace plugtherm::sim::zone
