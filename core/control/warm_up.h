// The set-point a learning controller warms (or pre-cools) the rooms to before occupancy
// (ControllerConfig::precondition_hours): the one its own decisions settled on an hour into the
// most recent occupied period (a morning, or a home's evening), so that the day starts where yesterday's rule ended up rather
// than where the evening left it. A pure function of the book, so a restart warms to the same.
#pragma once

#include <vector>

#include "core/control/controller_config.h"
#include "core/control/transition.h"

namespace plugtherm::control {

// `fallback_c` (the current set-point) when the book holds no such morning.
double WarmUpSetpoint(const ControllerConfig& config, const std::vector<Transition>& book, double fallback_c);

}  // namespace plugtherm::control
