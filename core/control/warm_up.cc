#include "core/control/warm_up.h"

#include "core/util/clock.h"

namespace plugtherm::control {

double WarmUpSetpoint(const ControllerConfig& config, const std::vector<Transition>& book, double fallback_c) {
  // The last transition of a first occupied hour: newest first, so a long book is read only
  // back to its last morning.
  for (auto t = book.rbegin(); t != book.rend(); ++t)
    if (ToCivil(t->step_time).hour == config.occupied_from_hour) return config.bounds.Clamp(t->setpoint_c);
  return fallback_c;
}

}  // namespace plugtherm::control
