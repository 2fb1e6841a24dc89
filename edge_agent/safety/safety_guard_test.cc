#include "edge_agent/safety/safety_guard.h"

#include <cmath>
#include <gtest/gtest.h>

namespace plugtherm::edge {
namespace {

control::Decision Held(double setpoint_c) {
  control::Decision d;
  d.setpoint_c = setpoint_c;
  d.hvac_on = true;
  d.source = control::SetpointSource::kHold;
  d.input_status = Status::InvalidArgument("indoor_c: stale");
  return d;
}

control::Decision Unoccupied() {
  control::Decision d;
  d.setpoint_c = 22;
  d.hvac_on = false;
  d.source = control::SetpointSource::kUnoccupied;
  return d;
}

control::Observation Room(double indoor_c) { return {5, 0, 40, indoor_c, NAN, 0}; }

TEST(SafetyGuard, AStaleSensorEndsInASafeStateAndRecovers) {
  SafetyGuard g({30, 7});
  const LocalSeconds t0 = FromCivil(2026, 1, 10, 12, 0);
  control::Decision d = g.Apply(Held(24), Room(NAN), t0, false, false);
  EXPECT_EQ(d.setpoint_c, 24);  // a hiccup: held
  EXPECT_TRUE(g.reason().empty());
  d = g.Apply(Held(24), Room(NAN), t0 + 29 * 60, false, false);
  EXPECT_EQ(d.setpoint_c, 24);
  d = g.Apply(Held(24), Room(NAN), t0 + 30 * 60, false, false);
  EXPECT_EQ(d.setpoint_c, 7);  // heating: the frost set-point
  EXPECT_TRUE(d.hvac_on);
  EXPECT_NE(g.reason().find("safe state (heating to the frost set-point 7 C)"), std::string::npos) << g.reason();
  d = g.Apply(Held(24), Room(NAN), t0 + 40 * 60, true, false);
  EXPECT_FALSE(d.hvac_on);  // cooling: off
  control::Decision fresh = Held(24);
  fresh.input_status = Status::Ok();
  d = g.Apply(fresh, Room(21), t0 + 50 * 60, false, false);
  EXPECT_EQ(d.setpoint_c, 24);  // readings back: the cycle's again
  EXPECT_TRUE(g.reason().empty());
  d = g.Apply(Held(24), Room(NAN), t0 + 51 * 60, false, false);
  EXPECT_EQ(d.setpoint_c, 24) << "the count starts again";
}

TEST(SafetyGuard, AnEmptyOrSwitchedOffHouseIsKeptFromFreezing) {
  SafetyGuard g({30, 7});
  const LocalSeconds t = FromCivil(2026, 1, 10, 2, 0);
  EXPECT_FALSE(g.Apply(Unoccupied(), Room(7.5), t, false, false).hvac_on);
  control::Decision d = g.Apply(Unoccupied(), Room(6.8), t, false, false);
  EXPECT_TRUE(d.hvac_on);
  EXPECT_EQ(d.setpoint_c, 8);
  EXPECT_NE(g.reason().find("frost protection: 6.8 C"), std::string::npos) << g.reason();
  EXPECT_TRUE(g.Apply(Unoccupied(), Room(7.6), t, false, false).hvac_on) << "on until a degree above the limit";
  EXPECT_FALSE(g.Apply(Unoccupied(), Room(8.0), t, false, false).hvac_on);
  // Switched off in Home Assistant: still protected.
  control::Decision off = Held(22);
  off.input_status = Status::Ok();
  off.hvac_on = false;
  EXPECT_TRUE(g.Apply(off, Room(6), t, false, true).hvac_on);
}

}  // namespace
}  // namespace plugtherm::edge
