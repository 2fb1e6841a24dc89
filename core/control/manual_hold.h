// How long a person's manual target lasts, whoever sets it (Home Assistant on the edge, a
// simulated occupant): the same rule, so what the simulator measures is what a home gets.
#pragma once

#include "core/control/controller_config.h"
#include "core/util/clock.h"

namespace plugtherm::control {

// When a manual target set at `now` (local seconds) ends: after hold_hours, or at the start of
// the next occupied period if that comes first (the schedule is the controller's).
LocalSeconds ManualTargetEnd(LocalSeconds now, double hold_hours, const ControllerConfig& config);

}  // namespace plugtherm::control
