#include "zone_sim/occupants/occupant.h"

#include <algorithm>
#include <cmath>

#include "core/control/manual_hold.h"

namespace plugtherm::sim::occupants {

std::optional<double> Occupant::Judge(LocalSeconds now, double pmv, double setpoint_c, const control::ControllerConfig& config) {
  if (manual_c_ && now >= manual_until_) manual_c_.reset();
  // Discomfort "for a while" is a run of the occupied steps just past: a night away breaks it.
  if (now - last_judged_ > config.period_s) uncomfortable_steps_ = 0;
  last_judged_ = now;
  const double felt = pmv - spec_.preference;
  uncomfortable_steps_ = std::isfinite(felt) && std::fabs(felt) > spec_.tolerance ? uncomfortable_steps_ + 1 : 0;
  if (uncomfortable_steps_ < spec_.patience_steps || now - last_change_ < spec_.min_interval_s) return manual_c_;
  // Too cold (felt < 0): warmer, whatever season; the dial stops at the thermostat's bounds.
  const double wanted = config.bounds.Clamp(setpoint_c + (felt < 0 ? spec_.change_c : -spec_.change_c));
  if (wanted == setpoint_c) return manual_c_;
  manual_c_ = wanted;
  manual_until_ = control::ManualTargetEnd(now, spec_.hold_hours, config);
  last_change_ = now;
  uncomfortable_steps_ = 0;
  const size_t week = static_cast<size_t>(std::max<int64_t>(0, (now - start_) / (7 * 86400)));
  if (per_week_.size() <= week) per_week_.resize(week + 1, 0);
  ++per_week_[week];
  return manual_c_;
}

void Occupant::Feel(double pmv) {
  own_abs_sum_ += std::isfinite(pmv) ? std::fabs(pmv - spec_.preference) : 3.0;  // 3: ISO 7730's worst
  ++steps_;
}

OccupantReport Occupant::Report(int weeks) const {
  std::vector<int64_t> per_week = per_week_;
  if (per_week.size() < static_cast<size_t>(weeks)) per_week.resize(static_cast<size_t>(weeks), 0);
  return {spec_.preference, per_week, steps_ ? own_abs_sum_ / static_cast<double>(steps_) : 0.0};
}

}  // namespace plugtherm::sim::occupants
