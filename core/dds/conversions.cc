#include "core/dds/conversions.h"

#include <fmt/format.h>

#include "core/learning/q_model_codec.h"
#include "core/util/range_check.h"
#include "core/util/zone_id.h"

namespace plugtherm::dds {

msg::Transition ToMessage(const control::Transition& t) {
  msg::Transition m;
  m.zone_id(t.zone_id);
  m.seq(t.seq);
  m.step_time_s(t.step_time);
  for (size_t i = 0; i < 4; ++i) {
    m.state()[i] = t.state[i];
    m.next_state()[i] = t.next_state[i];
  }
  m.action(static_cast<uint8_t>(t.action));
  m.energy_kwh(t.energy_kwh);
  m.pmv(t.pmv);
  m.next_pmv(t.next_pmv);
  m.terminal(t.terminal);
  m.setpoint_c(t.setpoint_c);
  m.manual(t.manual);
  m.source(static_cast<uint8_t>(t.source));
  return m;
}

msg::Setpoint ToSetpoint(const std::string& zone_id, int64_t step, const control::Decision& d) {
  msg::Setpoint sp;
  sp.zone_id(zone_id);
  sp.step(step);
  sp.setpoint_c(d.setpoint_c);
  sp.hvac_on(d.hvac_on);
  sp.source(static_cast<uint8_t>(d.source));
  return sp;
}

msg::ModelUpdate ToMessage(const storage::StoredModel& m, uint64_t request_id) {
  msg::ModelUpdate u;
  u.zone_id(m.zone_id);
  u.version(m.version);
  u.request_id(request_id);
  u.trained_up_to_seq(m.trained_up_to_seq);
  u.model(m.bytes);
  return u;
}

msg::TrainRequest ToMessage(const control::RetrainRequest& r, uint64_t config_digest) {
  msg::TrainRequest m;
  m.zone_id(r.zone_id);
  m.request_id(r.request_id);
  m.up_to_seq(r.up_to_seq);
  m.tradeoff(r.tradeoff);
  m.init_seed(r.init_seed);
  m.base_version(r.base_version);
  m.base_model(learning::EncodeQModel(r.base_model));
  m.config_digest(config_digest);
  return m;
}

Result<control::RetrainRequest> FromMessage(const msg::TrainRequest& m, const learning::MlpShape& network) {
  auto base = learning::DecodeQModel(m.base_model(), network);
  if (!base.ok()) return base.status();
  control::RetrainRequest r;
  r.zone_id = m.zone_id();
  r.request_id = m.request_id();
  r.up_to_seq = m.up_to_seq();
  r.tradeoff = m.tradeoff();
  r.init_seed = m.init_seed();
  r.base_version = m.base_version();
  r.base_model = std::move(base).value();
  return r;
}

namespace {

// Local civil seconds from 1970 to 2200: anything else is not a time a zone can be at.
constexpr double kLatestTime = 7.3e9;
constexpr double kLargestSeq = 9e15;          // exact in a double
constexpr size_t kLargestModelBytes = 4 << 20;  // 8 layers of 256 units is 2 MiB

// The zone id first: every message's error names its zone, so the id must be printable.
Status CheckZone(const char* type, const std::string& zone_id) {
  if (Status s = ValidateZoneId(zone_id); !s.ok()) return Status::InvalidArgument(fmt::format("{}: {}", type, s.message()));
  return Status::Ok();
}

double D(int64_t v) { return static_cast<double>(v); }

// A transition's source is a learning controller's move (never a hold, an unoccupied or a warm-up
// step, which close no transition, nor a baseline's policy), and manual exactly when marked manual.
Status CheckTransitionSource(const msg::Transition& m) {
  const uint8_t v = m.source();
  const bool known = v <= static_cast<uint8_t>(control::kLastSetpointSource);
  const auto s = static_cast<control::SetpointSource>(v);
  const bool possible = known && s != control::SetpointSource::kHold && s != control::SetpointSource::kUnoccupied &&
                        s != control::SetpointSource::kPolicy && s != control::SetpointSource::kWarmUp;
  if (!possible || m.manual() != (s == control::SetpointSource::kManual))
    return Status::InvalidArgument(
        fmt::format("transition {} #{}: source {} with manual {}", m.zone_id(), m.seq(), v, m.manual() ? 1 : 0));
  return Status::Ok();
}

}  // namespace

Result<control::Transition> FromMessage(const msg::Transition& m) {
  if (Status s = CheckZone("transition", m.zone_id()); !s.ok()) return s;
  if (m.action() > 2) return Status::InvalidArgument(fmt::format("transition {} #{}: action {}", m.zone_id(), m.seq(), m.action()));
  if (m.seq() < 1) return Status::InvalidArgument(fmt::format("transition {}: sequence {} < 1", m.zone_id(), m.seq()));
  if (Status s = CheckTransitionSource(m); !s.ok()) return s;
  const std::string where = fmt::format("transition {} #{}", m.zone_id(), m.seq());
  if (Status s = CheckRanges({{"seq", D(m.seq()), 1, kLargestSeq},
                              {"step_time_s", D(m.step_time_s()), 0, kLatestTime},
                              {"energy_kwh", m.energy_kwh(), 0, 1e3},
                              {"pmv", m.pmv(), -100, 100},
                              {"next_pmv", m.next_pmv(), -100, 100},
                              {"setpoint_c", m.setpoint_c(), control::kSetpointLowestC, control::kSetpointHighestC}},
                             where);
      !s.ok())
    return s;
  for (size_t i = 0; i < 4; ++i)
    if (Status s = CheckRanges({{"state", m.state()[i], -1e4, 1e4}, {"next_state", m.next_state()[i], -1e4, 1e4}}, where);
        !s.ok())
      return s;
  control::Transition t;
  t.zone_id = m.zone_id();
  t.seq = m.seq();
  t.step_time = m.step_time_s();
  for (size_t i = 0; i < 4; ++i) {
    t.state[i] = static_cast<float>(m.state()[i]);
    t.next_state[i] = static_cast<float>(m.next_state()[i]);
  }
  t.action = static_cast<control::Action>(m.action());
  t.energy_kwh = m.energy_kwh();
  t.pmv = m.pmv();
  t.next_pmv = m.next_pmv();
  t.terminal = m.terminal();
  t.setpoint_c = m.setpoint_c();
  t.manual = m.manual();
  t.source = static_cast<control::SetpointSource>(m.source());
  return t;
}

control::Observation ToObservation(const msg::ZoneState& s) {
  control::Observation o;
  o.outdoor_c = s.outdoor_c();
  o.solar_w_m2 = s.solar_w_m2();
  o.indoor_rh_pct = s.indoor_rh_pct();
  o.indoor_c = s.indoor_c();
  o.mean_radiant_c = s.mean_radiant_c();
  o.energy_kwh = s.energy_kwh();
  if (s.hvac_running() == kHvacHeating) o.cooling = false;
  if (s.hvac_running() == kHvacCooling) o.cooling = true;
  return o;
}

void SetReadings(const control::Observation& o, msg::ZoneState& s) {
  s.outdoor_c(o.outdoor_c);
  s.solar_w_m2(o.solar_w_m2);
  s.indoor_rh_pct(o.indoor_rh_pct);
  s.indoor_c(o.indoor_c);
  s.mean_radiant_c(o.mean_radiant_c);
  s.energy_kwh(o.energy_kwh);
  s.hvac_running(!o.cooling ? kHvacIdle : *o.cooling ? kHvacCooling : kHvacHeating);
}

Status CheckReceived(const msg::ZoneState& m) {
  if (Status s = CheckZone("zone state", m.zone_id()); !s.ok()) return s;
  return CheckRanges({{"step", D(m.step()), 0, kLargestSeq},
                      {"time_s", D(m.time_s()), 0, kLatestTime},
                      {"hvac_running", static_cast<double>(m.hvac_running()), kHvacIdle, kHvacCooling}},
                     "zone state " + m.zone_id());
}

Status CheckReceived(const msg::Setpoint& m) {
  if (Status s = CheckZone("setpoint", m.zone_id()); !s.ok()) return s;
  return CheckRanges({{"step", D(m.step()), 0, kLargestSeq},
                      {"setpoint_c", m.setpoint_c(), control::kSetpointLowestC, control::kSetpointHighestC},
                      {"source", static_cast<double>(m.source()), 0, static_cast<double>(control::kLastSetpointSource)}},
                     "setpoint " + m.zone_id());
}

Status CheckReceived(const msg::TrainRequest& m) {
  if (Status s = CheckZone("train request", m.zone_id()); !s.ok()) return s;
  return CheckRanges({{"up_to_seq", D(m.up_to_seq()), 1, kLargestSeq},
                      {"tradeoff", m.tradeoff(), 0, 1},
                      {"base_model bytes", static_cast<double>(m.base_model().size()), 0, kLargestModelBytes}},
                     fmt::format("train request {} of zone {}", m.request_id(), m.zone_id()));
}

Status CheckReceived(const msg::ModelUpdate& m) {
  if (Status s = CheckZone("model update", m.zone_id()); !s.ok()) return s;
  return CheckRanges({{"trained_up_to_seq", D(m.trained_up_to_seq()), 0, kLargestSeq},
                      {"model bytes", static_cast<double>(m.model().size()), 0, kLargestModelBytes}},
                     fmt::format("model update {} of zone {}", m.version(), m.zone_id()));
}

Status CheckReceived(const msg::BookWatermark& m) {
  if (Status s = CheckZone("book watermark", m.zone_id()); !s.ok()) return s;
  return CheckRanges({{"contiguous_seq", D(m.contiguous_seq()), 0, kLargestSeq}}, "book watermark " + m.zone_id());
}

Status CheckReceived(const msg::TrainRefusal& m) { return CheckZone("train refusal", m.zone_id()); }

Status CheckReceived(const msg::AgentStatus& m) {
  if (Status s = CheckZone("agent status", m.zone_id()); !s.ok()) return s;
  return CheckRanges({{"book_seq", D(m.book_seq()), 0, kLargestSeq}, {"step", D(m.step()), 0, kLargestSeq}},
                     "agent status " + m.zone_id());
}

}  // namespace plugtherm::dds
