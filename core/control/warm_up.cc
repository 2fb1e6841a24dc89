#include "core/control/warm_up.h"

#include "core/util/clock.h"

namespace plugtherm::control {

double WarmUpSetpoint(const ControllerConfig& config, const std::vector<Transition>& book, double fallback_c) {
  // The last transition of a first occupied hour: newest first, so a long book is read only
  // back to its last period's start.
  for (auto t = book.rbegin(); t != book.rend(); ++t)
    if (config.occupancy.IsFirstHour(t->step_time)) return config.bounds.Clamp(t->setpoint_c);
  return fallback_c;
}

}  // namespace plugtherm::control
