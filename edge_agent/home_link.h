// The edge agent's side that faces a real home: sensor sources (IIO, MQTT), set-point sinks
// (MQTT, exec) and Home Assistant (discovery, state, commands), built from AgentConfig::home.
// Everything runs on the agent's loop: MQTT events are taken from the client's queue in Poll.
//
// The agent's hooks: Poll in its loop; FillReadings and Decide where a step happens; Publish
// after each decision. Commands change what Decide does: mode off (the device is switched off at
// once and at every step; the agent keeps recording: manual steps at the held set-point), a
// manual target (wins until ManualTargetEnd, then learning resumes), a preset (a new trade-off,
// applied to the cycle; Home Assistant's "none": the configured one).
#pragma once

#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/decision_cycle.h"
#include "core/dds/topics.h"
#include "edge_agent/agent_config.h"
#include "edge_agent/changeover_store.h"
#include "edge_agent/home_assistant/commands.h"
#include "edge_agent/home_assistant/user_settings.h"
#include "edge_agent/mqtt/mqtt_client.h"
#include "edge_agent/outputs/setpoint_sink.h"
#include "edge_agent/safety/safety_guard.h"
#include "edge_agent/sources/reading_set.h"

namespace plugtherm::edge {

class HomeLink {
 public:
  using LogFn = std::function<void(const std::string&)>;
  // Null when the config has no home tables (DDS only, as under the simulator).
  static Result<std::unique_ptr<HomeLink>> Create(const AgentConfig& config, LogFn log);
  ~HomeLink();

  // Takes every queued MQTT event: readings, commands, (re)connections.
  void Poll(int64_t wall_s, LocalSeconds local_now, control::DecisionCycle& cycle);
  // Whether the agent steps on its own timer (indoor_c is ours), and whether a step is due.
  bool DrivesSteps() const { return readings_.DrivesSteps(); }
  bool StepDue(int64_t wall_s);
  // The next whole ZoneState from a simulated house (readings.zone_state_topic), if any.
  bool TakeZoneState(msg::ZoneState& state);
  // Whether steps come over MQTT (a simulated house): the agent's loop then waits on MQTT.
  bool StatesOverMqtt() const { return !config_.home.zone_state_topic.empty(); }
  void WaitForEvent(std::chrono::milliseconds timeout) { client_->Wait(timeout); }
  // Overlays the configured readings; the problems, if any (the fields are then NaN). Without
  // an energy reading, a device that reports its running state and has a rated power gives the
  // step's energy as time running x rated power, up to `state_time_s` in a simulated house (its
  // clock is the house's, StatesOverMqtt) and up to `wall_s` in a real one.
  Status FillReadings(control::Observation& obs, int64_t wall_s, int64_t state_time_s);
  // The step under the current mode and manual target, with what the presence sensor says
  // (Observation::present).
  control::Decision Decide(control::DecisionCycle& cycle, const control::Observation& obs, LocalSeconds local_now);
  // Sends the decision to the sinks (unless mode is off) and the agent's state to MQTT.
  void Publish(const control::Decision& d, const msg::AgentStatus& status);
  uint64_t rejected_commands() const { return rejected_commands_; }
  // Why the last decision was overridden for safety (a dead sensor, frost); empty: it was not.
  const std::string& safety_reason() const { return safety_.reason(); }
  HvacMode mode() const { return mode_; }

 private:
  HomeLink(const AgentConfig& config, LogFn log);
  void OnConnected();
  void OnMessage(const mqtt::Event& e, int64_t wall_s, LocalSeconds local_now, control::DecisionCycle& cycle);
  void Refuse(const std::string& topic, const Status& why);
  Status OfferDeviceReport(const std::string& payload, int64_t wall_s);
  // When a report that carries no time of its own arrived: by the house's clock in a simulated
  // house (StatesOverMqtt), by the wall clock in a real one.
  double ReportClockS(int64_t wall_s) const { return StatesOverMqtt() ? device_now_s_ : static_cast<double>(wall_s); }
  // `setpoint_c`: the cycle's, what an Off command carries (a valve wants a number with "off").
  void SetMode(HvacMode mode, LocalSeconds local_now, double setpoint_c);
  // Whether the device cools at `local_now`: the changeover's side ([device] changeover = "auto"),
  // else the summer months' (ComfortAssumptions::IsSummer).
  bool Cooling(LocalSeconds local_now) const;
  // [device] changeover = "auto", at the first decision: resumed from the state directory's
  // evidence unless it is days old or the device runs the other side, else on the device's side,
  // else on the weather's.
  void StartChangeover(const control::Observation& measured, LocalSeconds local_now);
  // The evidence to the state directory after every step, each different failure logged once.
  void SaveChangeover();
  // [device] changeover = "auto": the step's readings and decision to the changeover, which may
  // turn the device's mode for the next step.
  void ObserveForChangeover(const control::Observation& measured, const control::Decision& d, LocalSeconds local_now,
                            bool occupied);
  SetpointCommand Command(double setpoint_c, bool hvac_on, int64_t step, control::SetpointSource source,
                          LocalSeconds local_now) const;
  // action_topic for `command`: the device's word when it reports one (HvacAction).
  void PublishAction(const SetpointCommand& command, double indoor_c);
  void SendSetpoint(const SetpointCommand& c);
  void PublishRetained(const std::string& topic, const std::string& payload);
  std::string PresetName(double tradeoff) const;
  // The person's settings to and from the state directory (home_settings.json).
  void RestoreSettings();
  void SaveSettings();

  AgentConfig config_;
  LogFn log_;
  HaTopics topics_;
  ReadingSet readings_;
  SafetyGuard safety_;
  RunningState device_;
  PresenceState presence_;
  PriceState price_;
  double cost_eur_ = 0;  // the energy of every step at its price, since the agent started
  double device_now_s_ = 0;  // the clock of a device report that carries no time of its own
  double last_running_s_ = 0;  // the device's running time in the step just ended
  // [device] changeover = "auto": made at the first decision (StartChangeover).
  std::optional<control::Changeover> changeover_;
  std::string last_changeover_save_error_;
  bool metered_ = false;  // an energy reading is configured
  std::unique_ptr<mqtt::Client> client_;
  std::vector<std::unique_ptr<SetpointSink>> sinks_;
  HvacMode mode_ = HvacMode::kAuto;
  std::optional<double> manual_c_;
  LocalSeconds manual_until_ = 0;
  double tradeoff_;
  double learnt_preference_ = 0;  // the cycle's, after the last decision
  bool tradeoff_applied_ = true;  // false: a restored preset still to be set on the cycle
  uint64_t rejected_commands_ = 0;
  uint64_t rejected_payloads_ = 0;
  int64_t next_step_wall_s_ = 0;
  std::deque<msg::ZoneState> zone_states_;
  std::string last_safety_log_;  // each safety reason logged once as it starts
  // Of the last decision: what an immediate manual set-point or Off answers and shows.
  int64_t last_step_ = 0;
  LocalSeconds last_local_ = 0;
  double last_indoor_c_ = std::numeric_limits<double>::quiet_NaN();
  bool publish_failed_ = false;  // logged once per outage
  std::string last_mqtt_error_;  // logged once until it changes or the client connects
  bool send_failed_ = false;
};

}  // namespace plugtherm::edge
