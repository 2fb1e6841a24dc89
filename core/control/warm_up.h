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

// How long before an occupied period that begins at `start_hour` (of the day) the heat pump
// starts (learn_warm_up), a multiple of kWarmUpLeadStepS in 0..precondition_hours: half of them
// for an empty book, then one step longer after each such period whose first hour's mean PMV was
// short of the rule's target by more than prior_deadband (cold in the heating months, warm in
// the cooling months), one step shorter after each that passed it. Each start hour learns its
// own: a home's morning follows a cold night, its evening a day of sun. Replayed over the book,
// so that a restart finds the same lead.
inline constexpr int64_t kWarmUpLeadStepS = 1800;
int64_t WarmUpLeadSeconds(const ControllerConfig& config, const std::vector<Transition>& book, double preference,
                          int start_hour);

// Whether `now` is in the warm-up before an occupied period: in the precondition_hours before
// it and, with learn_warm_up, within that period's learnt lead.
bool InWarmUp(const ControllerConfig& config, const std::vector<Transition>& book, double preference, LocalSeconds now);

}  // namespace plugtherm::control
