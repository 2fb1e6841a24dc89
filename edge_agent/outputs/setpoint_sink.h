// Where the edge agent's set-point goes besides DDS: an MQTT topic with a payload template (a
// Zigbee valve through zigbee2mqtt, a Home Assistant climate entity) or an exec hook (a relay, an
// IR blaster). A sink that fails logs and is counted by the caller; the agent goes on.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <sys/types.h>
#include <vector>

#include "core/util/status.h"
#include "edge_agent/mqtt/mqtt_client.h"

namespace plugtherm::edge {

struct SetpointCommand {
  double setpoint_c = 0;
  bool hvac_on = false;
  int64_t step = 0;    // the step this answers (a simulated house in lockstep)
  uint8_t source = 0;  // control::SetpointSource
  bool cooling = false;  // the season's side (ComfortAssumptions::IsSummer): the device cools
};

// Placeholders in a template: {setpoint} (degrees C, shortest exact form: 21, 21.5), {mode}
// ("heat" or "cool" when the device is driven, "off" when not: zigbee2mqtt's system_mode),
// {hvac_on} (true/false), {step} and {source} (its number). Any other {...} is an error, caught
// when the config is read.
Status CheckTemplate(const std::string& text);
std::string ExpandTemplate(const std::string& text, const SetpointCommand& c);

class SetpointSink {
 public:
  virtual ~SetpointSink() = default;
  virtual Status Send(const SetpointCommand& c) = 0;
  // Called from the agent's loop between sends (a hook past its timeout is stopped here).
  virtual void Poll() {}
  virtual std::string Describe() const = 0;
};

// Not owning `client`; it must outlive the sink.
std::unique_ptr<SetpointSink> MakeMqttSink(mqtt::Client* client, std::string topic, std::string payload, bool retain);

// Runs argv[0] (an absolute path) with execv, every argument expanded: no shell, so a value can
// never become a command; without the agent's descriptors beyond stdin, stdout and stderr. One
// run at a time: while the last one runs a new set-point is not sent (an error); a run longer
// than `timeout_s` (wall time) is killed with its process group. Finished runs are reaped at
// each Send, and a non-zero exit or a timeout is reported then.
inline constexpr double kDefaultExecTimeoutS = 30;
std::unique_ptr<SetpointSink> MakeExecSink(std::vector<std::string> argv, double timeout_s = kDefaultExecTimeoutS);

}  // namespace plugtherm::edge
