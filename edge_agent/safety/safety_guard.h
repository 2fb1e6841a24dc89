// What the device gets when the agent cannot know better: the decision cycle holds its
// set-point through missing readings, which is right for a sensor's hiccup and wrong for a
// sensor that died (the heat pump would run on a stale set-point for ever). After
// stale_fallback_minutes of holding, the device goes to a safe state: heating, the frost
// set-point; cooling, off. And whatever the cycle says, an empty house (or one switched off in
// Home Assistant) below frost_protection_c is heated to a degree above it, as Nest's safety
// temperature does. Both end by themselves when the readings come back or the room is warm.
#pragma once

#include <optional>
#include <string>

#include "core/control/decision_cycle.h"
#include "core/control/frost_protection.h"
#include "core/util/clock.h"

namespace plugtherm::edge {

struct SafetyConfig {
  double stale_fallback_minutes = 30;  // [safety] stale_fallback_minutes, 1..1440
  double frost_protection_c = control::kDefaultFrostProtectionC;  // [safety] frost_protection_c, 5..15
};

class SafetyGuard {
 public:
  explicit SafetyGuard(SafetyConfig config) : config_(config) {}
  // The decision the device gets for `d`, made from `obs` at `now`; `cooling`: the season's side.
  // `device_off`: the person switched it off (frost protection still applies).
  control::Decision Apply(control::Decision d, const control::Observation& obs, LocalSeconds now, bool cooling, bool device_off);
  // Why the last Apply overrode the cycle; empty when it did not.
  const std::string& reason() const { return reason_; }

 private:
  SafetyConfig config_;
  std::optional<LocalSeconds> holding_since_;
  bool frost_ = false;  // heating against frost until a degree above the limit
  std::string reason_;
};

}  // namespace plugtherm::edge
