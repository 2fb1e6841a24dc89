// plugtherm-edge's configuration: a TOML file (deploy/config/edge.example.toml documents every
// key), then command-line flags on top. A bad key or value is an error naming the file and key.
#pragma once

#include <string>
#include <vector>

#include "core/control/controller_config.h"
#include "core/util/status.h"
#include "core/util/toml_keys.h"
#include "edge_agent/home_assistant/discovery.h"
#include "edge_agent/outputs/setpoint_sink.h"
#include "edge_agent/safety/safety_guard.h"
#include "edge_agent/sources/running_state.h"
#include "edge_agent/sources/presence.h"
#include "edge_agent/sources/price.h"
#include "edge_agent/sources/source_config.h"

namespace plugtherm::edge {

// ---- The agent in a real home: sensors, outputs, Home Assistant over MQTT ----------------
// Tables [mqtt], [readings] (and [readings.<reading>]), [setpoint.mqtt], [setpoint.exec],
// [home_assistant], [safety], [device], [presence], [price]; all optional: without them the agent hears and drives DDS only.
struct MqttConfig {
  std::string url;            // "mqtt://host:port" or "mqtts://host:port" (TLS); empty: no MQTT
  std::string client_id;      // empty: plugtherm-<zone_id>
  std::string username;
  std::string password_file;  // the password, first line of this file (not in the TOML)
  std::string base_topic;     // empty: plugtherm/<zone_id>
  // mqtts:// only: the CA the broker's certificate must chain to (empty: the system's), and a
  // client certificate and its key (both or neither; the key readable by its owner only).
  std::string ca_file, cert_file, key_file;
};

struct HomeConfig {
  MqttConfig mqtt;
  std::vector<ReadingSourceConfig> readings;
  double step_every_s = 0;        // own step timer when indoor_c is a source; 0: period_s
  std::string zone_state_topic;   // a simulated house: whole ZoneStates as JSON (core/dds/mqtt_house_json.h)
  std::string setpoint_topic;     // [setpoint.mqtt]; empty: none
  std::string setpoint_payload = "{setpoint}";
  bool setpoint_retain = false;
  std::vector<std::string> exec_command;  // [setpoint.exec]; empty: none
  double exec_timeout_s = kDefaultExecTimeoutS;  // [setpoint.exec] timeout_s: a longer run is killed
  bool home_assistant = false;    // [home_assistant] present (needs [mqtt])
  HomeAssistantConfig ha;
  SafetyConfig safety;            // [safety]
  DeviceConfig device;            // [device]: what the device reports of itself
  PresenceConfig presence;        // [presence]: whether anyone is home (wins over the schedule)
  PriceConfig price;              // [price]: the electricity price now and ahead (reported, billed)
};

enum class TrainerMode { kEmbedded, kRemote };

struct AgentConfig {
  std::string zone_id;
  int domain_id = 0;
  std::string profile_file;       // Fast DDS XML profile; empty: loopback default
  std::string dds_link;           // dds::LinkTiming by name (loopback, lan, wifi); empty: by the profile
  std::string security_dir;       // DDS-Security files (deploy/security/make-pki.sh); empty: off
  std::string state_dir = ".";    // book.sqlite and models.sqlite live here
  TrainerMode trainer = TrainerMode::kEmbedded;
  double remote_timeout_s = 10;   // then the embedded trainer retrains instead
  bool lockstep = false;          // simulated time: the clock follows ZoneState.time_s
  int stale_periods = 3;          // no reading for this many periods: hold and flag it
  bool exit_with_parent = false;  // stop when the process that started us is gone (co-simulation)
  // The product's learning controller unless the file's `controller` key names another.
  control::ControllerConfig controller = control::PresetConfig(control::ControllerVariant::kNfq);
  HomeConfig home;
};

// The Setpoint deadline this agent offers on DDS, in milliseconds (dds::NodeOptions::
// command_deadline_ms). The agent answers every step (each [readings] step_every_s when its own
// indoor reading drives the steps, else each ZoneState, every period_s) and, hearing no reading,
// holds after stale_periods steps and then every period: a Setpoint leaves at least every
// stale_periods + 1 steps, and a step that retrains first waits for the trainer
// (remote_timeout_s) and then trains itself (kRetrainAllowanceS). 0 in lockstep, whose time is
// the simulator's (it waits for each step's Setpoint itself). A device on DDS asks for no less
// (or it hears nothing).
int64_t SetpointDeadlineMs(const AgentConfig& config);
// The step timer's length when the agent's own indoor reading drives the steps: [readings]
// step_every_s, else period_s.
double TimerStepSeconds(const AgentConfig& config);
// A local retrain's wall time allowed for in the deadline: 3.4 s on a Pi Zero by the README's
// estimate, with room for a larger network.
inline constexpr double kRetrainAllowanceS = 10;

// Reads `path` into `config` (keys not in the file keep their values).
Status LoadAgentConfig(const std::string& path, AgentConfig& config);
Status ValidateAgentConfig(const AgentConfig& config);

// The home tables of `table` (part of LoadAgentConfig); each value is checked as it is read.
Status ReadHomeKeys(const toml::table& table, TomlKeys& top, const std::string& path, HomeConfig& home);
// What needs more than one value: MQTT readings, outputs and Home Assistant need [mqtt].
Status ValidateHomeConfig(const HomeConfig& home);

}  // namespace plugtherm::edge
