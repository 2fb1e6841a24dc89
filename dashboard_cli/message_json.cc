#include "dashboard_cli/message_json.h"

#include <cmath>

#include "core/control/decision_cycle.h"

namespace plugtherm::dash {
namespace {

// JSON has no NaN: a missing measurement is null.
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json Array4(const std::array<double, 4>& a) { return {Num(a[0]), Num(a[1]), Num(a[2]), Num(a[3])}; }

}  // namespace

const char* SourceName(uint8_t source) {
  return source <= static_cast<uint8_t>(control::kLastSetpointSource) ? control::ToString(static_cast<control::SetpointSource>(source)) : "unknown";
}

nlohmann::json ToJson(const msg::ZoneState& m) {
  return {{"zone_id", m.zone_id()},       {"step", m.step()},
          {"time_s", m.time_s()},         {"outdoor_c", Num(m.outdoor_c())},
          {"solar_w_m2", Num(m.solar_w_m2())}, {"indoor_rh_pct", Num(m.indoor_rh_pct())},
          {"indoor_c", Num(m.indoor_c())}, {"mean_radiant_c", Num(m.mean_radiant_c())},
          {"energy_kwh", Num(m.energy_kwh())}, {"hvac_running", m.hvac_running()}};
}

nlohmann::json ToJson(const msg::Setpoint& m) {
  return {{"zone_id", m.zone_id()}, {"step", m.step()}, {"setpoint_c", Num(m.setpoint_c())},
          {"hvac_on", m.hvac_on()}, {"source", SourceName(m.source())}};
}

nlohmann::json ToJson(const msg::Transition& m) {
  return {{"zone_id", m.zone_id()},       {"seq", m.seq()},
          {"step_time_s", m.step_time_s()}, {"state", Array4(m.state())},
          {"action", m.action()},         {"next_state", Array4(m.next_state())},
          {"energy_kwh", Num(m.energy_kwh())}, {"pmv", Num(m.pmv())},
          {"next_pmv", Num(m.next_pmv())}, {"terminal", m.terminal()},
          {"setpoint_c", Num(m.setpoint_c())}};
}

nlohmann::json ToJson(const msg::TrainRequest& m) {
  return {{"zone_id", m.zone_id()},   {"request_id", m.request_id()}, {"up_to_seq", m.up_to_seq()},
          {"tradeoff", m.tradeoff()}, {"init_seed", m.init_seed()},   {"base_version", m.base_version()},
          {"base_model_bytes", m.base_model().size()}, {"config_digest", m.config_digest()}};
}

nlohmann::json ToJson(const msg::TrainRefusal& m) {
  return {{"zone_id", m.zone_id()},
          {"request_id", m.request_id()},
          {"agent_digest", m.agent_digest()},
          {"trainer_digest", m.trainer_digest()}};
}

nlohmann::json ToJson(const msg::ModelUpdate& m) {
  return {{"zone_id", m.zone_id()},
          {"version", m.version()},
          {"request_id", m.request_id()},
          {"trained_up_to_seq", m.trained_up_to_seq()},
          {"model_bytes", m.model().size()}};
}

nlohmann::json ToJson(const msg::AgentStatus& m) {
  return {{"zone_id", m.zone_id()},
          {"time_s", m.time_s()},
          {"step", m.step()},
          {"indoor_c", Num(m.indoor_c())},
          {"indoor_rh_pct", Num(m.indoor_rh_pct())},
          {"pmv", Num(m.pmv())},
          {"setpoint_c", Num(m.setpoint_c())},
          {"source", SourceName(m.source())},
          {"epsilon", Num(m.epsilon())},
          {"td_error", Num(m.td_error())},
          {"model_version", m.model_version()},
          {"last_retrain_time_s", m.last_retrain_time_s()},
          {"failsafe_active", m.failsafe_active()},
          {"holding", m.holding()},
          {"trainer_reachable", m.trainer_reachable()},
          {"rejected_models", m.rejected_models()},
          {"rejected_readings", m.rejected_readings()},
          {"book_seq", m.book_seq()},
          {"retrains", m.retrains()},
          {"terminal_events", m.terminal_events()},
          {"remote_answered", m.remote_answered()},
          {"remote_refused", m.remote_refused()},
          {"remote_fallbacks", m.remote_fallbacks()},
          {"hold_reason", m.hold_reason()},
          {"rejected_commands", m.rejected_commands()}};
}

nlohmann::json ToJson(const msg::BookWatermark& m) {
  return {{"zone_id", m.zone_id()}, {"contiguous_seq", m.contiguous_seq()}};
}

}  // namespace plugtherm::dash
