#include "core/control/occupant_preference.h"

#include <algorithm>
#include <cmath>

#include "core/control/action_selector.h"

namespace plugtherm::control {

int ManualChange(const Transition* before, const Transition& t) {
  if (before == nullptr || !t.manual || t.source != SetpointSource::kManual || t.setpoint_c == before->setpoint_c) return 0;
  return t.setpoint_c > before->setpoint_c ? 1 : -1;
}

double LearnedPreference(const ControllerConfig& config, const std::vector<Transition>& ts) {
  if (!config.learn_preference) return 0;
  double preference = 0;
  for (size_t i = 1; i < ts.size(); ++i) {
    const int change = ManualChange(&ts[i - 1], ts[i]);
    if (change == 0) continue;
    const double target = RuleTarget(config, ts[i].step_time, preference);
    if (std::fabs(ts[i].pmv - target) > kPreferenceSteadyBand) continue;
    preference = std::clamp(preference + change * kPreferenceStep, -kPreferenceLimit, kPreferenceLimit);
  }
  return preference;
}

}  // namespace plugtherm::control
