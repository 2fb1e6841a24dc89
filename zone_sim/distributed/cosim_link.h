// The simulator's side of a distributed run (DESIGN.md section 3): it starts a trainer and one
// edge agent per zone as separate processes on this machine, publishes each zone's ZoneState
// for step k, waits for every zone's Setpoint for step k (with a timeout and a counted miss),
// restarts a process that dies (within a bounded budget), and stops everything at the end.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller_config.h"
#include "core/dds/dds_node.h"
#include "core/dds/topics.h"
#include "edge_agent/mqtt/mqtt_client.h"
#include "zone_sim/distributed/child_process.h"

namespace plugtherm::sim::distributed {

struct CosimOptions {
  int domain_id = -1;           // -1: derived from the process id
  std::string state_dir;        // empty: a fresh folder under /tmp
  std::string bin_dir;          // where plugtherm-edge and plugtherm-trainer are
  double setpoint_timeout_s = 60;
  double remote_timeout_s = 3;  // the agents' wait for the trainer before training locally
  // Controller keys for every agent (--config) and the trainer (--controller-config); empty: defaults.
  std::string controller_config_file;
  // What the run is (its arguments, one per line), kept in the state dir as run-manifest.txt. A
  // state dir that holds a run is refused, so the books never mix two copies of the same days,
  // unless `resume`: then the manifests must match and the run continues. The agents answer the
  // steps they have committed from their books, so the simulator replays from the first step
  // and the result is the uninterrupted run's.
  std::string run_manifest;
  bool resume = false;
  // Non-empty (mqtt://HOST:PORT): the simulator is the house over MQTT, as real sensors and a
  // valve would be (core/dds/mqtt_house_json.h); each agent reads and writes MQTT only, but for
  // the trainer and its AgentStatus on DDS. Empty: everything over DDS.
  std::string mqtt_url;
  // With mqtt_url: the house sends no energy reading, only its heat pump's running state
  // (dds::MqttDeviceTopic), and each agent estimates the energy from it and this rated power.
  bool no_energy_meter = false;
  double device_rated_power_w = 0;
  // Words put before each child's command line, split at spaces (no quoting), with {child}
  // replaced by "trainer" or the zone id: e.g. "ip netns exec lan-{child}" runs every process in
  // its own network namespace. ip netns exec and env exec, so the supervised pid stays the child's.
  std::string child_prefix;
  // Trainers splitting the zones (trainer_service/zone_assignment.h), 1..kMaxCosimTrainers. One
  // is the child "trainer"; several are "trainer0", "trainer1", ..., each its id and state dir.
  int trainers = 1;
  // DDS-Security folder (core/dds/security.h): the simulator joins as "sim" with every zone's
  // partition and passes --security to each child. Empty: off.
  std::string security_dir;
};

inline constexpr int kMaxCosimTrainers = 16;

struct AgentLaunch {
  std::string zone_id;
  control::ControllerConfig config;  // tradeoff, seed, occupied hours go on the command line
};

class CosimLink {
 public:
  static Result<std::unique_ptr<CosimLink>> Start(const CosimOptions& options, const std::vector<AgentLaunch>& agents);
  ~CosimLink();

  // `device_running_s`: how long the heat pump ran since the zone's previous state, which a house
  // without a meter reports instead of its energy (`cooling`: as cooling).
  Status PublishState(const msg::ZoneState& state, double device_running_s, bool cooling);
  // The agent's answer to `step`, or nothing after the timeout (a miss).
  std::optional<msg::Setpoint> AwaitSetpoint(const std::string& zone_id, int64_t step);
  // The agent's latest status, once it reports at least `step`.
  std::optional<msg::AgentStatus> AwaitStatus(const std::string& zone_id, int64_t step);

  // Waits until the trainer's book holds everything each agent recorded (bounded), so that a
  // run stops with nothing in flight.
  void Drain();

  // Ok while every process runs or is being restarted; the error once one was given up (see
  // ChildProcess): the run must then stop and report it.
  Status status() const { return failure_; }
  int misses() const { return misses_; }
  // Samples refused as received (dds::CheckReceived): a refused set-point is a miss too.
  int refused() const { return refused_; }
  int restarts() const;
  const std::string& state_dir() const { return options_.state_dir; }
  int domain_id() const { return options_.domain_id; }

 private:
  explicit CosimLink(CosimOptions o) : options_(std::move(o)) {}
  Status Supervise();
  static Status ClaimStateDir(const CosimOptions& o);
  std::unique_ptr<ChildProcess> MakeChild(const std::string& child, const std::string& name, std::vector<std::string> argv) const;
  void DrainSetpoints();
  void DrainStatus();
  void SendState(const msg::ZoneState& state);
  void SendDeviceRun(const std::string& zone_id, double from_s, double running_s, bool cooling);
  void WaitForSetpoints();
  // The agent's --config, written in the state dir: the controller keys with the run's comfort
  // months (AgentControllerKeys), and the MQTT house's tables when there is one.
  Result<std::string> AgentConfigFile(const std::string& zone_id, const control::ComfortAssumptions& comfort) const;
  Result<std::string> WriteAgentConfig(const std::string& zone_id, const std::string& text) const;
  bool Refused(const Status& s);

  CosimOptions options_;
  Status StartTrainers(const std::vector<AgentLaunch>& agents);
  std::vector<std::unique_ptr<ChildProcess>> trainers_;
  std::map<std::string, std::unique_ptr<ChildProcess>> agents_;
  std::unique_ptr<dds::Node> node_;
  std::optional<dds::Writer<msg::ZoneState>> states_;
  std::optional<dds::Reader<msg::Setpoint>> setpoints_;
  std::optional<dds::Reader<msg::AgentStatus>> status_;
  std::optional<dds::Reader<msg::BookWatermark>> watermarks_;
  std::unique_ptr<edge::mqtt::Client> mqtt_;
  std::map<std::string, int64_t> watermark_;
  // Per zone, the answers heard for steps not yet awaited (a restarted or resumed agent may
  // answer a later step first).
  std::map<std::string, std::map<int64_t, msg::Setpoint>> setpoints_heard_;
  std::map<std::string, msg::AgentStatus> latest_status_;
  std::map<std::string, msg::ZoneState> last_state_;
  int misses_ = 0;
  Status failure_;
  int refused_ = 0;
};

}  // namespace plugtherm::sim::distributed
