// Whether the device is running, as it reports it (zigbee2mqtt's running_state "heat" / "idle",
// a heat pump's on/off, a smart plug's power above zero): what Home Assistant shows as the
// thermostat's action, and, with the device's rated power, the energy of a home without a
// meter (time running x rated power).
#pragma once

#include <optional>
#include <string>

#include "core/control/changeover.h"
#include "core/util/status.h"

namespace plugtherm::edge {

// The largest rated power a home's device may declare ([device] rated_power_w).
inline constexpr double kMaxRatedPowerW = 100000;

struct DeviceConfig {
  std::string running_topic;  // [device] running_topic; empty: the device reports nothing
  std::string running_field;  // its JSON field (a.b for nested); empty: the payload itself
  // [device] time_field: the report's own time, epoch milliseconds (zigbee2mqtt's last_seen with
  // last_seen: epoch). Empty: a report counts from when it arrives. A device that stamps its
  // reports is timed by its own clock, whatever the broker's delays.
  std::string time_field;
  double rated_power_w = 0;   // [device] rated_power_w; 0: unknown, no energy estimate
  // [device] changeover: "months" (the controller's summer months say when the device cools) or
  // "auto" (the thermostat's changeover from the room, core/control/changeover.h: for a heat pump
  // switched between heating and cooling, no month rule); changeover_evidence_s its evidence_s.
  std::string changeover = "months";
  control::ChangeoverOptions changeover_options;
  bool AutoChangeover() const { return changeover == "auto"; }
};

// One report: running or idle, and which way when the device says (Observation::cooling).
struct RunningReport {
  bool running = false;
  std::optional<bool> cooling;  // "cool", "cooling": true; "heat", "heating": false; else empty
};
// Running: "heat", "heating", "cool", "cooling", "on", "true", true or a number above 0.
// Idle: "idle", "off", "false", false or 0. Anything else is refused, naming the value.
Result<RunningReport> ParseRunning(const std::string& payload, const std::string& field);
// The report's time in seconds from its epoch-milliseconds `time_field`; refused unless a finite
// number >= 0.
Result<double> ReportTimeSeconds(const std::string& payload, const std::string& time_field);

class RunningState {
 public:
  // A report made at `at_s`. One older than the last report or Take counts from then: time
  // never runs backwards, so a late report cannot make the device run for negative seconds.
  Status Offer(const std::string& payload, const std::string& field, double at_s);
  bool known() const { return running_.has_value(); }
  bool running() const { return running_.value_or(false); }
  // Seconds it ran since the last call (time-weighted between reports), then starts again.
  double TakeRunningSeconds(double now_s);
  // Which way it last ran since the last call (true cooling, false heating; empty: it did not
  // run, or never said which way), then starts again from the way it runs now.
  std::optional<bool> TakeDirection();

 private:
  void RunUntil(double t_s);

  std::optional<bool> running_;
  std::optional<bool> direction_;      // of the current run
  std::optional<bool> ran_direction_;  // the last way it ran since TakeDirection
  double since_s_ = 0;     // of the current state, or of the last Take
  double accumulated_s_ = 0;
};

}  // namespace plugtherm::edge
