// What Home Assistant shows the device doing (its climate entity's hvac_action, on action_topic),
// from the agent's own command and the room: the agent has no word from the device itself.
#pragma once

#include "edge_agent/outputs/setpoint_sink.h"

namespace plugtherm::edge {

// "off" when the command switches the device off; else "heating" (or "cooling") while the room
// is on the far side of the set-point, "idle" once it is there. A missing reading (NaN): "idle".
const char* HvacAction(const SetpointCommand& command, double indoor_c);

}  // namespace plugtherm::edge
