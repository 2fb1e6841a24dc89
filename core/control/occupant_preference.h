// What the people in the room want, learnt from what they do. Each time a person changes the
// set-point by hand (a manual transition whose set-point differs from the one before it), and
// the zone was then near the rule's own target (so they disagree with the target, not with a
// cold morning the heat pump is still catching up on), the comfort target moves
// kPreferenceStep PMV their way: up when they raised the set-point, down when they lowered it.
// Once the target is where they are comfortable they stop changing it, and so does the target.
//
// A pure function of the book and the configuration, so a restart, a received model or another
// process holding the same book learns the same preference.
#pragma once

#include <vector>

#include "core/control/controller_config.h"
#include "core/control/transition.h"

namespace plugtherm::control {

inline constexpr double kPreferenceStep = 0.1;
// Never beyond the edge of the comfort zone the guard keeps (comfort_limit 0.75).
inline constexpr double kPreferenceLimit = 0.6;
// "Near the target": within this of the rule's target (with the preference learnt so far).
inline constexpr double kPreferenceSteadyBand = 0.3;

// +1 when `t` is a person raising the set-point from `before`'s, -1 lowering it, else 0.
int ManualChange(const Transition* before, const Transition& t);

// The PMV offset of the rule's target after every transition of `ts` (oldest first); 0 when
// config.learn_preference is off.
double LearnedPreference(const ControllerConfig& config, const std::vector<Transition>& ts);

}  // namespace plugtherm::control
