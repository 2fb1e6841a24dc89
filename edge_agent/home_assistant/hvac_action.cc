#include "edge_agent/home_assistant/hvac_action.h"

namespace plugtherm::edge {

const char* HvacAction(const SetpointCommand& c, double indoor_c) {
  if (!c.hvac_on) return "off";
  if (c.cooling) return indoor_c > c.setpoint_c ? "cooling" : "idle";
  return indoor_c < c.setpoint_c ? "heating" : "idle";
}

}  // namespace plugtherm::edge
