// The simulated house over MQTT (plugtherm-sim run --mqtt): the wire format of one step's
// readings (simulator -> agent, topic plugtherm-sim/<zone>/state) and of the agent's answer
// (agent -> simulator, plugtherm-sim/<zone>/setpoint), as JSON. Numbers are written in their
// shortest round-trip form, so a run over MQTT sees the same bits as one over DDS; NaN (a
// reading not measured) is null.
#pragma once

#include <string>

#include "core/dds/topics.h"
#include "core/util/status.h"

namespace plugtherm::dds {

std::string MqttStateTopic(const std::string& zone_id);
std::string MqttSetpointTopic(const std::string& zone_id);
// The agent's set-point payload, a template of the edge's [setpoint.mqtt] (placeholders of
// edge_agent/outputs/setpoint_sink.h).
inline constexpr char kMqttSetpointTemplate[] =
    R"({"step": {step}, "setpoint_c": {setpoint}, "hvac_on": {hvac_on}, "source": {source}})";

// A house without an energy meter (plugtherm-sim run --no-energy-meter) reports its heat pump
// as a zigbee2mqtt radiator valve does, on plugtherm-sim/<zone>/device: {"running_state": "heat"
// | "cool" | "idle", "last_seen": epoch milliseconds}, the agent's [device] fields.
std::string MqttDeviceTopic(const std::string& zone_id);
inline constexpr char kMqttDeviceRunningField[] = "running_state";
inline constexpr char kMqttDeviceTimeField[] = "last_seen";
std::string DeviceReportToJson(const std::string& running_state, double at_s);

std::string ZoneStateToJson(const msg::ZoneState& s);
// Refuses a payload that is not such an object; the readings are checked later, by the cycle.
Result<msg::ZoneState> ZoneStateFromJson(const std::string& payload, const std::string& zone_id);
Result<msg::Setpoint> SetpointFromJson(const std::string& payload, const std::string& zone_id);

}  // namespace plugtherm::dds
