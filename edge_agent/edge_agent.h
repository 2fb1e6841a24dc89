// plugtherm-edge's node: ZoneState in, Setpoint out, with the core decision cycle between,
// its own Transitions Book and model registry under the state directory, and the trainer
// service (or the embedded trainer) behind the cycle's retrains.
//
// Crash consistency: each step is committed to book.sqlite in one transaction (its transition,
// its answer, the whole resume state: the cycle's SaveState and the agent's counters) before its
// set-point goes out, and every model is in the registry before a committed state names it. So
// kill -9 at any point, then a restart, continues exactly where the last commit left off: a
// step answered before the crash is answered again from the book (lockstep: a repeated step,
// or a whole run replayed by `plugtherm-sim run --resume`, gets the same answer), and a step
// not committed is redone from the same state, giving the same transition, retrain and model.
// A state dir whose book has fewer transitions than its registry's models were trained on, or
// than the trainer's watermark, was lost or emptied: the agent refuses to go on, naming it.
//
// The remote retrain is one flow inside the step: send the request; wait for the answer to that
// request id (or its refusal, or the timeout, then train locally), resending from memory the
// transitions the trainer's watermarks ask for. Every other ModelUpdate (a model pushed unasked,
// an answer to another or an old request, a late one) is refused, counted in
// AgentStatus.rejected_models and logged with its writer; with the embedded trainer the agent
// does not read ModelUpdate at all (model_acceptance.h).
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "core/control/decision_cycle.h"
#include "core/dds/dds_node.h"
#include "core/dds/topics.h"
#include "core/storage/model_registry.h"
#include "core/storage/transitions_book.h"
#include "core/util/state_record.h"
#include "edge_agent/agent_config.h"
#include "core/util/fault_points.h"
#include "edge_agent/home_link.h"

namespace plugtherm::edge {

// What the agent reads from the machine besides its config, injectable so a test can drive it.
struct AgentEnv {
  // Every wall time the agent reads (staleness, timers, local time when not in lockstep); null:
  // SystemWallClock(). Not owned; must outlive the agent. (The trainer's answer timeout runs on
  // std::chrono::steady_clock: an interval of this process, not a time of day.)
  const WallClock* wall_clock = nullptr;
  // The parent's process id, watched for AgentConfig::exit_with_parent; null: getppid().
  std::function<int64_t()> parent_pid;
};

class EdgeAgent {
 public:
  static Result<std::unique_ptr<EdgeAgent>> Create(const AgentConfig& config, AgentEnv env = {});
  ~EdgeAgent();
  // Serves until *stop becomes true. Never throws; bad input is logged and counted. An error:
  // the agent must not go on (its book is behind the trainer's).
  Status Run(const std::atomic<bool>& stop);

 private:
  class RemoteRetrainer;  // edge_agent/remote_retrainer.h
  void LogLine(const std::string& line) const;
  EdgeAgent(AgentConfig config, AgentEnv env);
  Status Start();
  // Continues from the state last committed in the state dir (nothing when it is new).
  Status Resume();
  Status RestoreAgentState(const StateRecord& r);
  StateRecord SaveState() const;
  // Commits the step just decided (see the crash consistency note above).
  void CommitStep(const msg::ZoneState& state, const control::Decision& d);
  // Lockstep: publishes again the answer committed for an earlier step; false when there is none.
  bool RepeatAnswer(int64_t step);
  void Answer(const msg::ZoneState& state, const control::Decision& d);
  void HandleState(const msg::ZoneState& state);
  void HoldForStaleReadings();
  // The state with the home's sensor readings on it (AgentConfig::home), and hold_reason_ set.
  msg::ZoneState WithHomeReadings(msg::ZoneState state);
  // A step of the agent's own timer (indoor_c read from a home source, no ZoneState).
  msg::ZoneState TimerState();
  // Between steps: refuses (counts and logs) every ModelUpdate, since none answers an open request.
  void DrainModelUpdates();
  // During a retrain: the trainer's accepted answer to `request`, if it has come; every other
  // update is refused, so no writer but the one answering can change the agent's model.
  std::optional<learning::QModel> TakeAnswer(const control::RetrainRequest& request);
  bool TakeRefusal(uint64_t request_id);
  void RefuseModel(const msg::ModelUpdate& update, const std::string& writer, const Status& why);
  bool NoNewerThanHeld(const msg::ModelUpdate& update) const;
  // The one way a model becomes the agent's: set on the cycle and saved in the registry, so a
  // restart resumes the newest model whoever trained it.
  void InstallModel(learning::QModel model, uint64_t version, int64_t trained_up_to_seq);
  void DrainWatermarks();
  // The transitions after `seq` held in memory: the step being decided may not be committed.
  // A trainer catching up publishes a watermark for each batch it stores, so within
  // kResendPatience of a whole resend only what lies beyond it goes again: answering every
  // watermark with the whole tail would send a gap a number of times that grows with its length.
  void ResendAfter(int64_t contiguous_seq);
  void PublishStatus(const msg::ZoneState& state, const control::Decision& d);
  void PublishTransition(const control::Transition& t);

  AgentConfig config_;
  AgentEnv env_;
  ManualClock clock_{0};  // the decision cycle's: wall local time, or ZoneState.time_s in lockstep
  std::unique_ptr<storage::TransitionsBook> book_;
  std::unique_ptr<storage::ModelRegistry> registry_;
  std::unique_ptr<dds::Node> node_;
  std::optional<dds::Reader<msg::ZoneState>> states_;
  std::optional<dds::Reader<msg::ModelUpdate>> models_;  // a remote trainer only: embedded, none is read
  std::optional<dds::Reader<msg::BookWatermark>> watermarks_;
  std::optional<dds::Writer<msg::Setpoint>> setpoints_;
  std::optional<dds::Writer<msg::Transition>> transitions_;
  std::optional<dds::Writer<msg::TrainRequest>> requests_;
  std::optional<dds::Reader<msg::TrainRefusal>> refusals_;
  std::optional<dds::Writer<msg::AgentStatus>> status_;
  std::unique_ptr<RemoteRetrainer> remote_;
  std::unique_ptr<control::DecisionCycle> cycle_;
  uint64_t digest_ = 0;                           // LearningConfigDigest of config_.controller
  uint64_t rejected_models_ = 0;
  // Zone states and watermarks refused as received (dds::CheckReceived); AgentStatus reports
  // them with the readings the cycle rejected.
  uint64_t refused_samples_ = 0;
  bool Refused(const Status& s);
  int64_t remote_answered_ = 0;
  int64_t remote_refused_ = 0;
  int64_t remote_fallbacks_ = 0;
  bool trainer_reachable_ = false;
  bool book_failing_ = false;  // the last book write failed (a full disk): say when it works again
  std::vector<control::Transition> unwritten_;  // recorded while the book refused writes
  int64_t resent_through_ = 0;                   // the last transition resent, and when
  std::chrono::steady_clock::time_point resent_at_;
  int64_t last_state_wall_s_ = 0;
  int64_t last_hold_wall_s_ = 0;
  msg::ZoneState last_state_;
  int64_t last_step_ = -1;  // lockstep: each step is decided once; a repeat gets the same answer
  FaultPoints faults_;
  Status fatal_;            // set when the agent must stop
  std::unique_ptr<HomeLink> home_;  // null: DDS only
  std::string hold_reason_;         // why the last step held; empty when it did not
  int64_t timer_steps_ = 0;
};

}  // namespace plugtherm::edge
