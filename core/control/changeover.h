// Automatic heat/cool changeover for a heat pump that works one way at a time (a reversible
// unit whose mode is switched, not a both-ways unit that follows one set-point): which way it
// works, chosen from what the thermostat measures, never from the calendar.
//
// Evidence against the current side is an occupied step whose occupants are past `comfort_pmv` on
// the far side (warm while heating, cool while cooling) while the device is idle and the room is
// `drift_c` past the side's set-point: the weather took it there, not the device. A room cold
// because it is cooled to a low set-point needs a higher set-point, not heating. Each such step
// counts by how far past the limit it is (whole from twice the limit); evidence for the side is
// the time the device ran it, warm-ups and the frost limit included. Both decay with `memory_s`
// and restart at a change. The mode turns once the evidence against reaches `evidence_s` and
// `outweigh` times the evidence for, and a side is kept `min_dwell_s` at least. A room nearing
// the frost limit is heated at once.
//
// Tuned on the Athens office and home in Athens and Denver under a fixed set-point and the
// schedule (the wrong days of mode_check.h); checked on BESTEST 600 and 900, Chicago and a
// southern year (docs and the closing note of session 13 hold the figures).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "core/control/frost_protection.h"
#include "core/util/clock.h"
#include "core/util/status.h"

namespace plugtherm::control {

struct ChangeoverOptions {
  double comfort_pmv = 0.5;           // an occupied step past +this (cooler than -this) is evidence
  double evidence_s = 600;            // idle occupied seconds past the far limit, decayed, that may turn it
  double outweigh = 4;                // ... if they are this many times the current side's running seconds
  double memory_s = 43200;            // the time constant both decay with
  double drift_c = 1;                 // the room this far past the current side's set-point
  double min_dwell_s = 4 * 3600;      // a side is kept at least this long (the frost limit excepted)
  // A reading after a longer gap (an outage, a clock step) counts as this long: one late
  // reading must not turn the mode by itself.
  double max_gap_s = 1800;
  double frost_c = kDefaultFrostProtectionC;
  double frost_margin_c = 2;          // below frost_c + this, cooling gives way to heating at once
};

// A refusal naming the option, for options no rule can work with.
Status ValidateChangeoverOptions(const ChangeoverOptions& o);

// One step's measurements, as the thermostat has them after the step.
struct ChangeoverReading {
  LocalSeconds time = 0;  // the step's; only differences are used, so it must not run backwards
  double indoor_c = 21;
  bool occupied = false;
  // The occupants' PMV in an occupied step (empty when it could not be computed).
  std::optional<double> pmv;
  // What the device did in the step: true cooled, false heated, empty idle; and for how long.
  std::optional<bool> ran_cooling;
  double running_s = 0;
  // The set-point of the current side (heat to, or cool to); NaN: not known, no drift asked.
  double setpoint_c = std::numeric_limits<double>::quiet_NaN();
};

// What a changeover has gathered: kept across an agent's restart (edge_agent/changeover_store.h),
// so that a power cut forgets neither the evidence nor how long the side has been kept.
struct ChangeoverEvidence {
  bool cooling = false;
  std::optional<LocalSeconds> last_time;   // of the last reading
  std::optional<LocalSeconds> changed_at;  // the last change (empty: none yet)
  double far_s = 0;                        // against the side, decayed seconds
  double current_s = 0;                    // for it: its running seconds, decayed
  int64_t changes = 0;
};

// Evidence no changeover gathers (seconds negative or not a number, a time outside 1970..2286,
// a change after the last reading, a count negative or past 10^9) is refused, naming the field.
Status ValidateChangeoverEvidence(const ChangeoverEvidence& e);

class Changeover {
 public:
  // Starts on the side that works against the weather: heating while it is colder outdoors than
  // in, else cooling (the first reading of a southern January cools).
  Changeover(ChangeoverOptions options, double first_indoor_c, double first_outdoor_c);
  // Starts on a known side (the device's own mode).
  Changeover(ChangeoverOptions options, bool cooling) : options_(options), cooling_(cooling) {}
  // Resumes where evidence that ValidateChangeoverEvidence accepts left off: the next reading
  // decays it over the time between, as if no reading had come in that time.
  Changeover(ChangeoverOptions options, const ChangeoverEvidence& e);

  ChangeoverEvidence evidence() const { return {cooling_, last_time_, changed_at_, far_s_, current_s_, changes_}; }

  void Observe(const ChangeoverReading& r);
  bool cooling() const { return cooling_; }
  int64_t changes() const { return changes_; }

 private:
  void Switch();
  // This step's weight as evidence against the current side: 0 (none) .. 1 (a whole step).
  double Against(const ChangeoverReading& r) const;

  ChangeoverOptions options_;
  bool cooling_;
  std::optional<LocalSeconds> last_time_;  // of the previous reading
  std::optional<LocalSeconds> changed_at_;  // the last change (empty: none yet)
  double far_s_ = 0;      // evidence against the current side, decayed seconds
  double current_s_ = 0;  // its running seconds, decayed
  int64_t changes_ = 0;
};

}  // namespace plugtherm::control
