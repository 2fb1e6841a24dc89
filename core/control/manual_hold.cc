#include "core/control/manual_hold.h"

#include <cmath>

namespace plugtherm::control {

LocalSeconds ManualTargetEnd(LocalSeconds now, double hold_hours, const ControllerConfig& config) {
  const LocalSeconds by_hours = now + static_cast<LocalSeconds>(std::llround(hold_hours * 3600));
  // The next hour boundary at which an unoccupied hour turns occupied.
  LocalSeconds hour_start = now - (now % 3600 + 3600) % 3600;
  for (int i = 0; i < 7 * 24; ++i) {
    const LocalSeconds next = hour_start + 3600;
    if (next >= by_hours) break;
    if (!config.IsOccupiedHour(ToCivil(hour_start).hour) && config.IsOccupiedHour(ToCivil(next).hour)) return next;
    hour_start = next;
  }
  return by_hours;
}

}  // namespace plugtherm::control
