#include "core/control/changeover.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/util/range_check.h"

namespace plugtherm::control {
namespace {
constexpr int64_t kMaxChangeoverChanges = 1000000000;
constexpr LocalSeconds kLatestChangeoverTime = 10000000000;  // 2286
}  // namespace

Status ValidateChangeoverOptions(const ChangeoverOptions& o) {
  // Named as the edge's [device] keys spell them (changeover_evidence_s).
  if (Status s = CheckRanges({{"changeover_comfort_pmv", o.comfort_pmv, 0.05, 3},
                              {"changeover_frost_c", o.frost_c, 0, 15},
                              {"changeover_frost_margin_c", o.frost_margin_c, 0, 10}});
      !s.ok())
    return s;
  return CheckRanges({{"changeover_evidence_s", o.evidence_s, 0, 7 * 86400},
                      {"changeover_outweigh", o.outweigh, 0, 100},
                      {"changeover_memory_s", o.memory_s, 3600, 30 * 86400},
                      {"changeover_drift_c", o.drift_c, 0, 10},
                      {"changeover_min_dwell_s", o.min_dwell_s, 0, 7 * 86400},
                      {"changeover_max_gap_s", o.max_gap_s, 1, 86400}});
}

Status ValidateChangeoverEvidence(const ChangeoverEvidence& e) {
  if (Status s = CheckRanges({{"far_s", e.far_s, 0, 1e12}, {"current_s", e.current_s, 0, 1e12}}); !s.ok()) return s;
  if (e.changes < 0) return Status::InvalidArgument(fmt::format("changes: {} is negative", e.changes));
  if (e.changes > kMaxChangeoverChanges)
    return Status::InvalidArgument(fmt::format("changes: {} is more than {}", e.changes, kMaxChangeoverChanges));
  // Times a clock can show (1970..2286): differences of them cannot overflow.
  for (auto [name, t] : {std::pair{"last_time", e.last_time}, std::pair{"changed_at", e.changed_at}})
    if (t && (*t < 0 || *t > kLatestChangeoverTime))
      return Status::InvalidArgument(fmt::format("{}: {} is not a time in 0..{}", name, *t, kLatestChangeoverTime));
  if (e.changed_at && !e.last_time) return Status::InvalidArgument("changed_at: a change without a reading");
  if (e.changed_at && *e.changed_at > *e.last_time) return Status::InvalidArgument("changed_at: after the last reading");
  return Status::Ok();
}

Changeover::Changeover(ChangeoverOptions options, const ChangeoverEvidence& e)
    : options_(options),
      cooling_(e.cooling),
      last_time_(e.last_time),
      changed_at_(e.changed_at),
      far_s_(e.far_s),
      current_s_(e.current_s),
      changes_(e.changes) {}

Changeover::Changeover(ChangeoverOptions options, double first_indoor_c, double first_outdoor_c)
    : options_(options), cooling_(first_outdoor_c > first_indoor_c) {}  // a missing reading (NaN) heats: frost is the worse risk

void Changeover::Switch() {
  cooling_ = !cooling_;
  far_s_ = current_s_ = 0;
  changed_at_ = last_time_;
  ++changes_;
}

double Changeover::Against(const ChangeoverReading& r) const {
  if (!r.occupied || !r.pmv || !std::isfinite(*r.pmv) || r.ran_cooling) return 0;
  const double far_pmv = cooling_ ? -*r.pmv : *r.pmv;
  // NaN set-point: no drift asked.
  const bool near_setpoint = cooling_ ? r.indoor_c > r.setpoint_c - options_.drift_c : r.indoor_c < r.setpoint_c + options_.drift_c;
  if (near_setpoint) return 0;
  return std::clamp((far_pmv - options_.comfort_pmv) / options_.comfort_pmv, 0.0, 1.0);
}

void Changeover::Observe(const ChangeoverReading& r) {
  const int64_t step_s = last_time_ && r.time > *last_time_ ? r.time - *last_time_ : 0;
  const double keep = std::exp(-static_cast<double>(step_s) / options_.memory_s);
  far_s_ *= keep;
  current_s_ *= keep;
  // A clock set back (a DST change, a Pi's clock before NTP) pauses the evidence until it passes
  // the last reading again, rather than leaving the last change in the future.
  if (!last_time_ || r.time > *last_time_) last_time_ = r.time;
  if (cooling_ && r.indoor_c < options_.frost_c + options_.frost_margin_c) return Switch();
  if (r.ran_cooling == cooling_) current_s_ += r.running_s;
  far_s_ += Against(r) * std::min(static_cast<double>(step_s), options_.max_gap_s);
  const bool dwelt = !changed_at_ || static_cast<double>(r.time - *changed_at_) >= options_.min_dwell_s;
  if (dwelt && far_s_ >= options_.evidence_s && far_s_ > options_.outweigh * current_s_) Switch();
}

}  // namespace plugtherm::control
