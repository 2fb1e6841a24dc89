// What the learning controller's network sees of a state: the four sensor values of the paper,
// optionally followed by what the paper's state lacks. Both are recomputed from a Transition's
// raw fields (state, set-point, step time), so the book and the DDS types carry no features and
// a trainer rebuilds exactly the agent's inputs.
#pragma once

#include "core/control/transition.h"
#include "core/learning/q_model.h"
#include "core/util/clock.h"

namespace plugtherm::control {

struct FeatureConfig {
  // The set-point in force before the action: with it, "keep" and "+1 C" mean one set-point
  // each, and Q can tell the house's best set-point from its current one.
  bool setpoint = false;
  // The local hour of day (fractional): the weather and the occupants follow the clock.
  bool hour_of_day = false;
  bool operator==(const FeatureConfig&) const = default;
};

// kStateSize plus one per added feature.
int FeatureCount(const FeatureConfig& config);

// Features of a state in which `setpoint_c` is in force at local time `t`.
learning::FeatureVector MakeFeatures(const FeatureConfig& config, const learning::StateVector& sensors,
                                     double setpoint_c, LocalSeconds t);

}  // namespace plugtherm::control
