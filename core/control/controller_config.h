// Every setting of the learning controller, with the defaults the README justifies.
// Values fixed by the paper are marked (paper); the rest are our choices for what it leaves open.
#pragma once

#include <cstdint>

#include "core/control/comfort_assumptions.h"
#include "core/control/rules.h"
#include "core/learning/exploration.h"
#include "core/learning/nfq_trainer.h"
#include "core/util/status.h"

namespace plugtherm::control {

struct ControllerConfig {
  double tradeoff = 0.5;              // (paper) 0 comfort only .. 1 energy only
  double comfort_limit = 0.75;        // (paper) |PMV| zone of function (EN 15251)
  SetpointBounds bounds;              // (paper) 20..27 C
  double initial_setpoint_c = 22.0;   // first set-point of a new controller
  int period_s = 600;                 // (paper) 10 minutes
  int occupied_from_hour = 6;         // (paper) controlled 06:00-21:00
  int occupied_until_hour = 21;
  // The controlled hours [occupied_from_hour, occupied_until_hour) of the local day.
  bool IsOccupiedHour(int hour) const { return hour >= occupied_from_hour && hour < occupied_until_hour; }
  // A pending transition older than this many periods is dropped rather than learned from
  // (the observation that would close it is missing).
  int max_transition_gap_periods = 2;
  ComfortAssumptions comfort;
  learning::MlpShape network;         // 4 inputs, 2 x 10 tanh, 3 linear outputs (one per action)
  learning::NfqConfig nfq;            // gamma 0.98 (paper), Rprop constants (DESIGN.md)
  learning::ExplorationConfig exploration;
  int min_transitions_to_train = 12;  // two hours of data before the first fit
  uint64_t seed = 1;
};

// Values no controller can run with (tradeoff outside 0..1, gamma outside [0, 1), no epochs,
// negative weight decay, a network that is neither action encoding): an error naming the value.
Status ValidateNfqConfig(const learning::NfqConfig& nfq);
Status ValidateControllerConfig(const ControllerConfig& config);

}  // namespace plugtherm::control
