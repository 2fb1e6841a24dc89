#include "edge_agent/home_assistant/hvac_action.h"

namespace plugtherm::edge {

const char* HvacAction(const SetpointCommand& c, double indoor_c, std::optional<bool> device_running) {
  const char* active = c.cooling ? "cooling" : "heating";
  if (device_running) return *device_running ? active : c.hvac_on ? "idle" : "off";
  if (!c.hvac_on) return "off";
  return (c.cooling ? indoor_c > c.setpoint_c : indoor_c < c.setpoint_c) ? active : "idle";
}

}  // namespace plugtherm::edge
