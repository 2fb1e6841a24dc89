// A simulated person with a thermal preference of their own: they feel neutral at PMV =
// preference (+0.4: likes it warm), and when the room has been off that by more than their
// tolerance for a while, they change the set-point by hand (a degree their way), at most once an
// hour. The change goes through the controller's manual path and lasts as a Home Assistant
// target does (control::ManualTargetEnd), so the learner sees what a real home shows it.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/control/controller_config.h"
#include "core/util/clock.h"

namespace plugtherm::sim::occupants {

struct OccupantSpec {
  double preference = 0;   // the PMV they feel neutral at (plugtherm-sim --occupant-preference)
  double tolerance = 0.3;  // |PMV - preference| they put up with
  int patience_steps = 3;  // uncomfortable steps in a row before they act (half an hour)
  int64_t min_interval_s = 3600;
  double change_c = 1.0;   // what they turn the dial by
  double hold_hours = 4;   // as Home Assistant's manual_hold_hours
};

// What one occupant did over a run.
struct OccupantReport {
  double preference = 0;
  std::vector<int64_t> overrides_per_week;  // from the first scored week
  double mean_abs_own_pmv = 0;              // mean |PMV - preference| over occupied steps
};

class Occupant {
 public:
  Occupant(OccupantSpec spec, LocalSeconds start) : spec_(spec), start_(start) {}
  // At an occupied step, the room at `pmv` and the thermostat at `setpoint_c`: the set-point the
  // person holds by hand now, if any (a new change, or one still lasting).
  std::optional<double> Judge(LocalSeconds now, double pmv, double setpoint_c, const control::ControllerConfig& config);
  // An occupied step's comfort on their own scale.
  void Feel(double pmv);
  // Over a run of `weeks` weeks (the weeks without a change count 0).
  OccupantReport Report(int weeks) const;

 private:
  OccupantSpec spec_;
  LocalSeconds start_;
  int uncomfortable_steps_ = 0;
  LocalSeconds last_judged_ = std::numeric_limits<LocalSeconds>::min() / 2;
  LocalSeconds last_change_ = std::numeric_limits<LocalSeconds>::min() / 2;
  std::optional<double> manual_c_;
  LocalSeconds manual_until_ = 0;
  std::vector<int64_t> per_week_;
  double own_abs_sum_ = 0;
  int64_t steps_ = 0;
};

}  // namespace plugtherm::sim::occupants
