// Whether the device is running, as it reports it (zigbee2mqtt's running_state "heat" / "idle",
// a heat pump's on/off, a smart plug's power above zero): what Home Assistant shows as the
// thermostat's action, and, with the device's rated power, the energy of a home without a
// meter (time running x rated power).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/util/status.h"

namespace plugtherm::edge {

struct DeviceConfig {
  std::string running_topic;  // [device] running_topic; empty: the device reports nothing
  std::string running_field;  // its JSON field (a.b for nested); empty: the payload itself
  double rated_power_w = 0;   // [device] rated_power_w; 0: unknown, no energy estimate
};

// Running: "heat", "heating", "cool", "cooling", "on", "true", true or a number above 0.
// Idle: "idle", "off", "false", false or 0. Anything else is refused, naming the value.
Result<bool> ParseRunning(const std::string& payload, const std::string& field);

class RunningState {
 public:
  // A report at `now_s` (wall seconds).
  Status Offer(const std::string& payload, const std::string& field, int64_t now_s);
  bool known() const { return running_.has_value(); }
  bool running() const { return running_.value_or(false); }
  // Seconds it ran since the last call (time-weighted between reports), then starts again.
  double TakeRunningSeconds(int64_t now_s);

 private:
  std::optional<bool> running_;
  int64_t since_s_ = 0;    // of the current state, or of the last Take
  double accumulated_s_ = 0;
};

}  // namespace plugtherm::edge
