// Whether anyone is at home, as a presence sensor says: a Home Assistant person ("home",
// "not_home") or occupancy binary_sensor ("on", "off") through mqtt_statestream, or
// zigbee2mqtt's {"occupancy": true}. When it knows, it wins over the schedule
// (ControllerConfig::occupancy): people home early are comfortable, an empty house is not
// heated; when it does not ("unknown", "unavailable", no message yet, or older than
// max_age_s), the schedule decides, and warm-up always follows the schedule (a sensor cannot
// say who is coming).
#pragma once

#include <optional>
#include <string>

#include "core/util/status.h"

namespace plugtherm::edge {

struct PresenceConfig {
  std::string topic;     // [presence] topic; empty: no sensor, the schedule alone
  std::string field;     // its JSON field (a.b for nested); empty: the payload itself
  double max_age_s = 0;  // a state this old is unknown again; 0: it holds until the next
};

// Home: "home", "on", "true", "occupied", "detected", true, a number above 0. Away: "not_home",
// "away", "off", "false", "clear", "unoccupied", false, 0. Unknown (nullopt): "unknown",
// "unavailable". Anything else is refused, naming the value. Any case.
Result<std::optional<bool>> ParsePresence(const std::string& payload, const std::string& field);

class PresenceState {
 public:
  // A report received at `at_s`; a refused one leaves the state as it was.
  Status Offer(const std::string& payload, const std::string& field, double at_s);
  // What the sensor says at `now_s`: nullopt when it does not know.
  std::optional<bool> At(double now_s, double max_age_s) const;

 private:
  std::optional<bool> present_;
  double at_s_ = 0;
};

}  // namespace plugtherm::edge
