#include "core/control/warm_up.h"

#include <algorithm>

#include "core/control/action_selector.h"
#include "core/util/clock.h"

namespace plugtherm::control {

double WarmUpSetpoint(const ControllerConfig& config, const std::vector<Transition>& book, double fallback_c) {
  // The last transition of a first occupied hour: newest first, so a long book is read only
  // back to its last period's start.
  for (auto t = book.rbegin(); t != book.rend(); ++t)
    if (config.occupancy.IsFirstHour(t->step_time)) return config.bounds.Clamp(t->setpoint_c);
  return fallback_c;
}

namespace {

// +1: the period's first hour was short of the rule's target; -1: it passed it; 0: near enough.
int ArrivalVerdict(const ControllerConfig& config, LocalSeconds hour_start, double mean_pmv, double preference) {
  const double target = RuleTarget(config, hour_start, preference);
  const bool cooling = config.comfort.IsSummer(ToCivil(hour_start).month);
  const double short_by = cooling ? mean_pmv - target : target - mean_pmv;
  if (short_by > config.prior_deadband) return 1;
  return short_by < 0 ? -1 : 0;
}

}  // namespace

int64_t WarmUpLeadSeconds(const ControllerConfig& config, const std::vector<Transition>& book, double preference,
                          int start_hour) {
  const int64_t max_s = static_cast<int64_t>(config.precondition_hours) * 3600;
  int64_t lead = max_s / 2 / kWarmUpLeadStepS * kWarmUpLeadStepS;
  LocalSeconds hour = -1;
  double pmv_sum = 0;
  int n = 0;
  const auto close_period = [&] {
    if (n > 0) lead = std::clamp(lead + ArrivalVerdict(config, hour, pmv_sum / n, preference) * kWarmUpLeadStepS, int64_t{0}, max_s);
    pmv_sum = 0;
    n = 0;
  };
  for (const Transition& t : book) {
    if (!config.occupancy.IsFirstHour(t.step_time) || ToCivil(t.step_time).hour != start_hour) continue;
    const LocalSeconds start = t.step_time - ((t.step_time % 3600) + 3600) % 3600;
    if (start != hour) {
      close_period();
      hour = start;
    }
    pmv_sum += t.pmv;
    ++n;
  }
  close_period();
  return lead;
}

bool InWarmUp(const ControllerConfig& config, const std::vector<Transition>& book, double preference, LocalSeconds now) {
  if (config.IsOccupied(now) || !config.IsWarmUp(now)) return false;  // not in precondition_hours before a period
  if (!config.learn_warm_up) return true;
  const LocalSeconds start = config.occupancy.NextPeriodStart(now);
  return start >= 0 && start - now <= WarmUpLeadSeconds(config, book, preference, ToCivil(start).hour);
}

}  // namespace plugtherm::control
