#include "core/control/manual_hold.h"

#include <cmath>

namespace plugtherm::control {

LocalSeconds ManualTargetEnd(LocalSeconds now, double hold_hours, const ControllerConfig& config) {
  const LocalSeconds by_hours = now + static_cast<LocalSeconds>(std::llround(hold_hours * 3600));
  const LocalSeconds period = config.occupancy.NextPeriodStart(now);
  return period >= 0 && period < by_hours ? period : by_hours;
}

}  // namespace plugtherm::control
