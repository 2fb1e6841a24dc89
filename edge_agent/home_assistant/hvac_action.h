// What Home Assistant shows the device doing (its climate entity's hvac_action, on action_topic):
// what the device says of itself when it reports a running state, else what the agent's own
// command and the room imply.
#pragma once

#include <optional>

#include "edge_agent/outputs/setpoint_sink.h"

namespace plugtherm::edge {

// With the device's word (`device_running`): "heating" (or "cooling") while it runs, else "idle"
// ("off" when the command switches it off). Without: "off" when the command switches it off,
// "heating" while the room is on the far side of the set-point, "idle" once it is there (and
// for a missing reading, NaN).
const char* HvacAction(const SetpointCommand& command, double indoor_c, std::optional<bool> device_running = std::nullopt);

}  // namespace plugtherm::edge
