#include "core/dds/mqtt_house_json.h"

#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace plugtherm::dds {
namespace {

using nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

Result<double> NumberOrNan(const json& j, const char* key) {
  if (!j.contains(key)) return Status::InvalidArgument(fmt::format("no field '{}'", key));
  if (j[key].is_null()) return std::nan("");
  if (!j[key].is_number()) return Status::InvalidArgument(fmt::format("field '{}' is not a number", key));
  return j[key].get<double>();
}

}  // namespace

std::string MqttStateTopic(const std::string& zone_id) { return "plugtherm-sim/" + zone_id + "/state"; }
std::string MqttSetpointTopic(const std::string& zone_id) { return "plugtherm-sim/" + zone_id + "/setpoint"; }

std::string MqttDeviceTopic(const std::string& zone_id) { return "plugtherm-sim/" + zone_id + "/device"; }

std::string DeviceReportToJson(const std::string& running_state, double at_s) {
  return json{{kMqttDeviceRunningField, running_state}, {kMqttDeviceTimeField, std::llround(at_s * 1000.0)}}.dump();
}

std::string ZoneStateToJson(const msg::ZoneState& s) {
  return json{{"step", s.step()},
              {"time_s", s.time_s()},
              {"outdoor_c", Num(s.outdoor_c())},
              {"solar_w_m2", Num(s.solar_w_m2())},
              {"indoor_rh_pct", Num(s.indoor_rh_pct())},
              {"indoor_c", Num(s.indoor_c())},
              {"mean_radiant_c", Num(s.mean_radiant_c())},
              {"energy_kwh", Num(s.energy_kwh())},
              {"hvac_running", s.hvac_running()}}
      .dump();
}

Result<msg::ZoneState> ZoneStateFromJson(const std::string& payload, const std::string& zone_id) {
  const json j = json::parse(payload, nullptr, false);
  if (!j.is_object() || !j.contains("step") || !j["step"].is_number_integer() || !j.contains("time_s") ||
      !j["time_s"].is_number_integer())
    return Status::InvalidArgument("zone state: not an object with integer step and time_s");
  msg::ZoneState s;
  s.zone_id(zone_id);
  s.step(j["step"].get<int64_t>());
  s.time_s(j["time_s"].get<int64_t>());
  const std::pair<const char*, void (msg::ZoneState::*)(double)> fields[] = {
      {"outdoor_c", &msg::ZoneState::outdoor_c},   {"solar_w_m2", &msg::ZoneState::solar_w_m2},
      {"indoor_rh_pct", &msg::ZoneState::indoor_rh_pct}, {"indoor_c", &msg::ZoneState::indoor_c},
      {"mean_radiant_c", &msg::ZoneState::mean_radiant_c}, {"energy_kwh", &msg::ZoneState::energy_kwh}};
  for (const auto& [key, set] : fields) {
    auto v = NumberOrNan(j, key);
    if (!v.ok()) return Status::InvalidArgument("zone state: " + v.status().message());
    (s.*set)(*v);
  }
  // Optional (a house that does not report its device's direction); its range is CheckReceived's.
  if (j.contains("hvac_running")) {
    if (!j["hvac_running"].is_number_unsigned() || j["hvac_running"].get<uint64_t>() > 255)
      return Status::InvalidArgument("zone state: hvac_running is not a small unsigned number");
    s.hvac_running(static_cast<uint8_t>(j["hvac_running"].get<uint64_t>()));
  }
  return s;
}

Result<msg::Setpoint> SetpointFromJson(const std::string& payload, const std::string& zone_id) {
  const json j = json::parse(payload, nullptr, false);
  if (!j.is_object() || !j.contains("step") || !j["step"].is_number_integer() || !j.contains("setpoint_c") ||
      !j["setpoint_c"].is_number() || !j.contains("hvac_on") || !j["hvac_on"].is_boolean() || !j.contains("source") ||
      !j["source"].is_number_unsigned() || j["source"].get<unsigned>() > 255)
    return Status::InvalidArgument("set-point: not an object with step, setpoint_c, hvac_on and source");
  msg::Setpoint s;
  s.zone_id(zone_id);
  s.step(j["step"].get<int64_t>());
  s.setpoint_c(j["setpoint_c"].get<double>());
  s.hvac_on(j["hvac_on"].get<bool>());
  s.source(static_cast<uint8_t>(j["source"].get<unsigned>()));
  return s;
}

}  // namespace plugtherm::dds
