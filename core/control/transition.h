// One step of experience as the Transitions Book keeps it: the raw quantities, not the cost,
// because the cost depends on the running scaler and the trade-off at training time.
#pragma once

#include <cstdint>
#include <string>

#include "core/control/setpoint_source.h"
#include "core/learning/q_model.h"
#include "core/util/clock.h"

namespace plugtherm::control {

enum class Action : int { kKeep = 0, kIncrease = 1, kDecrease = 2 };

struct Transition {
  std::string zone_id;
  int64_t seq = 0;              // per zone, from 1, contiguous
  LocalSeconds step_time = 0;   // when the action was taken
  learning::StateVector state{};
  Action action = Action::kKeep;
  learning::StateVector next_state{};
  double energy_kwh = 0;        // HVAC electricity during the step
  double pmv = 0;               // at state
  double next_pmv = 0;          // at next_state
  bool terminal = false;
  double setpoint_c = 0;        // the set-point the action produced
  // The set-point was not the agent's choice (a manual target, or the agent not driving the
  // device): kept for the record and the cost scalers, never learnt from as an action.
  bool manual = false;
  // Who chose the action (kManual when manual).
  SetpointSource source = SetpointSource::kRule;
};

}  // namespace plugtherm::control
