#include "edge_agent/safety/safety_guard.h"

#include <cmath>
#include <fmt/format.h>

namespace plugtherm::edge {

control::Decision SafetyGuard::Apply(control::Decision d, const control::Observation& obs, LocalSeconds now, bool cooling,
                                     bool device_off) {
  reason_.clear();
  if (d.input_status.ok()) {
    holding_since_.reset();
  } else if (!holding_since_) {
    holding_since_ = now;
  }
  if (holding_since_ && now - *holding_since_ >= static_cast<int64_t>(std::llround(config_.stale_fallback_minutes * 60))) {
    d.hvac_on = !cooling && !device_off;
    d.setpoint_c = config_.frost_protection_c;
    reason_ = fmt::format("readings missing for {:.1f} min: safe state ({})", static_cast<double>(now - *holding_since_) / 60,
                          d.hvac_on ? fmt::format("heating to the frost set-point {} C", config_.frost_protection_c) : "off");
    return d;
  }
  // Frost, from a reading the cycle accepted: a room the cycle does not heat, heated to a degree
  // above the limit, then left again.
  const bool idle = !d.hvac_on || device_off;
  if (!d.input_status.ok() || !std::isfinite(obs.indoor_c) || !idle) {
    frost_ = false;
    return d;
  }
  if (obs.indoor_c < config_.frost_protection_c) frost_ = true;
  if (obs.indoor_c >= config_.frost_protection_c + 1) frost_ = false;
  if (!frost_) return d;
  d.hvac_on = true;
  d.setpoint_c = config_.frost_protection_c + 1;
  reason_ = fmt::format("frost protection: {:.1f} C, heating to {} C", obs.indoor_c, d.setpoint_c);
  return d;
}

}  // namespace plugtherm::edge
