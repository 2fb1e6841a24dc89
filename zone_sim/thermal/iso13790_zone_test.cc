#include "zone_sim/thermal/iso13790_zone.h"

#include <gtest/gtest.h>

namespace plugtherm::sim::thermal {
namespace {

Iso13790Params Params() {
  Iso13790Params p;
  p.floor_area_m2 = 48;
  p.h_ve_w_k = 18.6;
  p.h_tr_is_w_k = 3.45 * 171.6;
  p.h_tr_w_w_k = 25.2;
  p.h_tr_ms_w_k = 9.1 * 137;
  p.h_tr_em_w_k = 43.1;
  p.c_m_j_k = 1.93e6;
  p.a_m_m2 = 137;
  p.a_t_m2 = 171.6;
  return p;
}

// Steady state: the heating power equals the network's conductance times the lift. In 5R1C the
// window and opaque paths both start at the surface node, behind H_tr_is; H_ve is in parallel.
TEST(Iso13790, SteadyHeatingMatchesTheConductances) {
  const Iso13790Params p = Params();
  Iso13790Zone z(p, 20);
  Iso13790Inputs in;
  in.outdoor_c = 0;
  in.heating_setpoint_c = 20;
  in.heating_capacity_w = 1e6;
  Iso13790Result r{};
  for (int i = 0; i < 2000; ++i) r = z.Step(in, 600);
  const double h_op = 1.0 / (1.0 / p.h_tr_em_w_k + 1.0 / p.h_tr_ms_w_k);
  EXPECT_NEAR(r.air_c, 20.0, 1e-9);
  const double envelope = 1.0 / (1.0 / p.h_tr_is_w_k + 1.0 / (p.h_tr_w_w_k + h_op));
  EXPECT_NEAR(r.hvac_w, (p.h_ve_w_k + envelope) * 20.0, 0.01);
}

TEST(Iso13790, FreeFloatSettlesAtOutdoorPlusGainsOverConductance) {
  const Iso13790Params p = Params();
  Iso13790Zone z(p, 5);
  Iso13790Inputs in;
  in.outdoor_c = 5;
  in.internal_conv_w = 400;
  Iso13790Result r{};
  for (int i = 0; i < 3000; ++i) r = z.Step(in, 600);
  const double h_op = 1.0 / (1.0 / p.h_tr_em_w_k + 1.0 / p.h_tr_ms_w_k);
  const double envelope = 1.0 / (1.0 / p.h_tr_is_w_k + 1.0 / (p.h_tr_w_w_k + h_op));
  EXPECT_NEAR(r.air_c, 5 + 400 / (p.h_ve_w_k + envelope), 1e-6);
}

TEST(Iso13790, CapacityLimitsTheHeatingAndDeadbandFloats) {
  Iso13790Zone z(Params(), 10);
  Iso13790Inputs in;
  in.outdoor_c = -10;
  in.heating_setpoint_c = 20;
  in.heating_capacity_w = 500;
  const Iso13790Result r = z.Step(in, 600);
  EXPECT_NEAR(r.hvac_w, 500, 1e-9);
  EXPECT_LT(r.air_c, 20);
  Iso13790Zone warm(Params(), 24);
  Iso13790Inputs deadband;
  deadband.outdoor_c = 24;
  deadband.heating_setpoint_c = 20;
  deadband.cooling_setpoint_c = 27;
  deadband.heating_capacity_w = deadband.cooling_capacity_w = 1e6;
  EXPECT_EQ(warm.Step(deadband, 600).hvac_w, 0.0);
}

TEST(Iso13790, CoolingHoldsTheUpperSetpoint) {
  Iso13790Zone z(Params(), 30);
  Iso13790Inputs in;
  in.outdoor_c = 35;
  in.solar_w = 2000;
  in.cooling_setpoint_c = 26;
  in.cooling_capacity_w = 1e6;
  const Iso13790Result r = z.Step(in, 600);
  EXPECT_NEAR(r.air_c, 26, 1e-9);
  EXPECT_LT(r.hvac_w, 0);
}

}  // namespace
}  // namespace plugtherm::sim::thermal
