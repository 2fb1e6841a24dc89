#include "edge_agent/edge_agent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <filesystem>
#include <fmt/format.h>

#include "core/control/learning_digest.h"
#include "core/dds/conversions.h"
#include "core/dds/security.h"
#include "core/storage/state_dir.h"
#include "core/learning/q_model_codec.h"
#include "edge_agent/model_acceptance.h"
#include "edge_agent/remote_retrainer.h"
#include "core/util/console.h"

namespace plugtherm::edge {
namespace {

void Log(const AgentConfig& c, const std::string& line) { PrintErr("plugtherm-edge[{}]: {}\n", c.zone_id, line); }

// A step's answer as committed: what its Setpoint and AgentStatus say.
StateRecord AnswerRecord(const msg::ZoneState& s, const control::Decision& d) {
  StateRecord r;
  r.Put("step", static_cast<int64_t>(s.step()));
  r.Put("time_s", static_cast<int64_t>(s.time_s()));
  r.Put("indoor_c", s.indoor_c());
  r.Put("indoor_rh_pct", s.indoor_rh_pct());
  r.Put("setpoint_c", d.setpoint_c);
  r.Put("hvac_on", d.hvac_on);
  r.Put("source", static_cast<int>(d.source));
  r.Put("pmv", d.pmv);
  r.Put("epsilon", d.epsilon);
  r.Put("td_error", d.td_error);
  return r;
}

Status ParseAnswer(const std::string& text, msg::ZoneState& s, control::Decision& d) {
  auto r = StateRecord::Parse(text);
  if (!r.ok()) return r.status();
  int64_t step = 0, time_s = 0;
  double indoor = 0, rh = 0;
  int source = 0;
  for (const Status& got : {r->Get("step", step), r->Get("time_s", time_s), r->Get("indoor_c", indoor),
                            r->Get("indoor_rh_pct", rh), r->Get("setpoint_c", d.setpoint_c), r->Get("hvac_on", d.hvac_on),
                            r->Get("source", source), r->Get("pmv", d.pmv), r->Get("epsilon", d.epsilon),
                            r->Get("td_error", d.td_error)})
    if (!got.ok()) return got;
  if (source < 0 || source > static_cast<int>(control::kLastSetpointSource))
    return Status::Corruption(fmt::format("answer: source {} is no set-point source", source));
  s.step(step);
  s.time_s(time_s);
  s.indoor_c(indoor);
  s.indoor_rh_pct(rh);
  d.source = static_cast<control::SetpointSource>(source);
  return Status::Ok();
}

// Held for the life of the process (the kernel lets go when it dies, kill -9 included): two
// agents on one state dir would interleave their commits.
Status LockStateDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = dir + "/LOCK";
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return Status::IoError(fmt::format("state dir {}: cannot open {}: {}", dir, path, std::strerror(errno)));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    close(fd);
    return Status::IoError(fmt::format("state dir {} is in use by another plugtherm-edge", dir));
  }
  return Status::Ok();  // fd stays open on purpose
}

}  // namespace

EdgeAgent::EdgeAgent(AgentConfig config, AgentEnv env) : config_(std::move(config)), env_(std::move(env)) {
  if (env_.wall_clock == nullptr) env_.wall_clock = &SystemWallClock();
  if (!env_.parent_pid) env_.parent_pid = [] { return static_cast<int64_t>(getppid()); };
}
EdgeAgent::~EdgeAgent() = default;

void EdgeAgent::LogLine(const std::string& line) const { Log(config_, line); }

Result<std::unique_ptr<EdgeAgent>> EdgeAgent::Create(const AgentConfig& config, AgentEnv env) {
  if (Status s = ValidateAgentConfig(config); !s.ok()) return s;
  std::unique_ptr<EdgeAgent> agent(new EdgeAgent(config, std::move(env)));
  if (Status s = agent->Start(); !s.ok()) return s;
  return agent;
}

Status EdgeAgent::Start() {
  if (Status s = LockStateDir(config_.state_dir); !s.ok()) return s;
  auto stores = storage::OpenStateDir(config_.state_dir);
  if (!stores.ok()) return stores.status();
  book_ = std::move(stores->book);
  registry_ = std::move(stores->registry);

  auto node = dds::Node::Create({config_.domain_id, "plugtherm-edge/" + config_.zone_id, config_.profile_file, config_.security_dir,
                                 dds::EdgeIdentity(config_.zone_id), {config_.zone_id}, {config_.zone_id},
                                 SetpointDeadlineMs(config_), config_.dds_link});
  if (!node.ok()) return node.status();
  node_ = std::move(node).value();
  const std::string& zone = config_.zone_id;
  auto states = node_->MakeZoneReader<msg::ZoneState>(zone);
  // With its own trainer the agent needs no model from anyone: nothing on the network can set it.
  if (config_.trainer == TrainerMode::kRemote) {
    auto models = node_->MakeZoneReader<msg::ModelUpdate>(zone);
    if (!models.ok()) return models.status();
    models_ = *models;
    if (config_.security_dir.empty())
      Log(config_, "warning: DDS-Security is off, so any host on this network can answer this agent's train requests "
                   "with a model of its own; give --security a folder from deploy/security/make-pki.sh");
  }
  auto marks = node_->MakeZoneReader<msg::BookWatermark>(zone);
  auto setpoints = node_->MakeWriter<msg::Setpoint>();
  auto transitions = node_->MakeWriter<msg::Transition>();
  auto requests = node_->MakeWriter<msg::TrainRequest>();
  auto status = node_->MakeWriter<msg::AgentStatus>();
  auto refusals = node_->MakeZoneReader<msg::TrainRefusal>(zone);
  for (const Status& s : {states.status(), marks.status(), setpoints.status(), transitions.status(),
                          requests.status(), status.status(), refusals.status()})
    if (!s.ok()) return s;
  refusals_ = *refusals;
  digest_ = control::LearningConfigDigest(config_.controller);
  states_ = *states;
  watermarks_ = *marks;
  setpoints_ = *setpoints;
  transitions_ = *transitions;
  requests_ = *requests;
  status_ = *status;

  control::DecisionCycle::Options options;
  if (config_.trainer == TrainerMode::kRemote) {
    remote_ = std::make_unique<RemoteRetrainer>(*this);
    options.retrainer = remote_.get();
  }
  options.retrain_on_open = false;
  // Published at once (a retrain in this step asks the trainer for it), committed after the step.
  options.on_transition = [this](const control::Transition& t) { PublishTransition(t); };
  options.append_to_book = false;
  auto cycle = control::DecisionCycle::Create(config_.controller, config_.zone_id, book_.get(), &clock_, options);
  if (!cycle.ok()) return cycle.status();
  cycle_ = std::move(cycle).value();
  faults_ = FaultPoints::FromEnvironment("PLUGTHERM_EDGE_FAULTS", config_.zone_id, config_.state_dir);
  if (!faults_.empty()) book_->SetBeforeCommitHook([this](int64_t seq) { if (seq > 0) faults_.At("commit", seq); });
  if (Status s = Resume(); !s.ok()) return s;
  auto home = HomeLink::Create(config_, [this](const std::string& line) { Log(config_, line); });
  if (!home.ok()) return home.status();
  home_ = std::move(home).value();
  last_state_wall_s_ = env_.wall_clock->UtcSeconds();
  return Status::Ok();
}

Status EdgeAgent::Resume() {
  const std::string& zone = config_.zone_id;
  const int64_t book_seq = cycle_->transitions().empty() ? 0 : cycle_->transitions().back().seq;
  auto trained = registry_->MaxTrainedUpToSeq(zone);
  if (!trained.ok()) return trained.status();
  // A model is saved before the step that trained it commits, so the registry may lead by one.
  if (*trained > book_seq + 1)
    return Status::Corruption(fmt::format(
        "state dir {}: the model registry holds a model trained on transitions 1..{} of zone {} but the book holds "
        "only {}: book.sqlite was lost or emptied. Restore it, or start afresh with an empty state dir (and remove "
        "this zone from the trainer's book)",
        config_.state_dir, *trained, zone, book_seq));
  auto saved = book_->LoadState(zone);
  if (!saved.ok()) return saved.status();
  uint64_t version = 0;
  if (*saved) {
    auto record = StateRecord::Parse(**saved);
    if (!record.ok()) return record.status();
    for (const Status& s : {cycle_->RestoreState(*record), RestoreAgentState(*record)})
      if (!s.ok()) return Status::Corruption(fmt::format("state dir {}: {}", config_.state_dir, s.message()));
    version = cycle_->model_version();
  } else {
    // A book written before the resume state existed: its newest model, and a fresh day.
    auto latest = registry_->Latest(zone);
    if (!latest.ok()) return latest.status();
    if (*latest) version = (*latest)->version;
  }
  if (version == 0) return Status::Ok();
  auto stored = registry_->Find(zone, version);
  if (!stored.ok()) return stored.status();
  if (!*stored)
    return Status::Corruption(fmt::format("state dir {}: the resume state names model version {}, which models.sqlite lacks",
                                          config_.state_dir, version));
  auto model = learning::DecodeQModel((*stored)->bytes, config_.controller.network);
  if (!model.ok()) return Status::Corruption(fmt::format("state dir {}: stored model: {}", config_.state_dir, model.status().message()));
  cycle_->SetModel(std::move(model).value(), version, (*stored)->trained_up_to_seq);
  Log(config_, fmt::format("resumed: model version {}, {} transitions in the book, last step {}", version,
                           cycle_->transitions().size(), last_step_));
  return Status::Ok();
}

StateRecord EdgeAgent::SaveState() const {
  StateRecord r = cycle_->SaveState();
  r.Put("agent.last_step", last_step_);
  r.Put("agent.rejected_models", rejected_models_);
  r.Put("agent.remote_answered", remote_answered_);
  r.Put("agent.remote_refused", remote_refused_);
  r.Put("agent.remote_fallbacks", remote_fallbacks_);
  return r;
}

Status EdgeAgent::RestoreAgentState(const StateRecord& r) {
  for (const Status& s : {r.Get("agent.last_step", last_step_), r.Get("agent.rejected_models", rejected_models_),
                          r.Get("agent.remote_answered", remote_answered_), r.Get("agent.remote_refused", remote_refused_),
                          r.Get("agent.remote_fallbacks", remote_fallbacks_)})
    if (!s.ok()) return s;
  return Status::Ok();
}

void EdgeAgent::CommitStep(const msg::ZoneState& state, const control::Decision& d) {
  const control::Transition* t = d.transition_recorded ? &cycle_->transitions().back() : nullptr;
  const int64_t step = config_.lockstep ? state.step() : -1;
  // Transitions the book refused (a full disk) go in first, so it keeps no hole once space returns.
  Status s = unwritten_.empty() ? Status::Ok() : book_->AppendAll(unwritten_);
  if (s.ok()) {
    unwritten_.clear();
    s = book_->CommitStep(config_.zone_id, t, step, AnswerRecord(state, d).text(), SaveState().text());
  }
  if (!s.ok()) {
    if (t != nullptr) unwritten_.push_back(*t);
    Log(config_, "book: " + s.message());
  } else if (book_failing_) {
    Log(config_, "book: writing again, nothing lost");
  }
  book_failing_ = !s.ok();
}

bool EdgeAgent::RepeatAnswer(int64_t step) {
  auto text = book_->LoadAnswer(config_.zone_id, step);
  if (!text.ok() || !*text) return false;
  msg::ZoneState state;
  state.zone_id(config_.zone_id);
  control::Decision d;
  if (Status s = ParseAnswer(**text, state, d); !s.ok()) {
    Log(config_, fmt::format("answer of step {}: {}", step, s.message()));
    return false;
  }
  Answer(state, d);
  return true;
}

msg::ZoneState EdgeAgent::WithHomeReadings(msg::ZoneState state) {
  hold_reason_.clear();
  // A step answered from the book needs no readings; taking them would take the device's running
  // time from the step that follows.
  if (!home_ || (config_.lockstep && state.step() <= last_step_)) return state;
  control::Observation o = dds::ToObservation(state);
  if (Status s = home_->FillReadings(o, env_.wall_clock->UtcSeconds(), state.time_s()); !s.ok()) hold_reason_ = s.message();
  dds::SetReadings(o, state);
  return state;
}

msg::ZoneState EdgeAgent::TimerState() {
  msg::ZoneState s;
  s.zone_id(config_.zone_id);
  s.step(++timer_steps_);
  s.time_s(env_.wall_clock->LocalNow());
  const double unread = std::nan("");  // a reading no source fills holds the step
  control::Observation o{unread, unread, unread, unread, unread, 0};  // no meter: the cost sees comfort only
  dds::SetReadings(o, s);
  return s;
}

void EdgeAgent::PublishTransition(const control::Transition& t) {
  if (Status s = transitions_->Write(dds::ToMessage(t)); !s.ok()) Log(config_, "transition not sent: " + s.message());
}

void EdgeAgent::RefuseModel(const msg::ModelUpdate& u, const std::string& writer, const Status& why) {
  ++rejected_models_;
  Log(config_, fmt::format("refused {} (from writer {})", why.message(), writer));
}

bool EdgeAgent::NoNewerThanHeld(const msg::ModelUpdate& u) const {
  // An answer installed already (sent twice by a trainer that got the request twice, or met
  // again latched after a restart) could change nothing: not a refusal worth counting.
  return u.version() <= cycle_->model_version();
}

void EdgeAgent::DrainModelUpdates() {
  if (!models_) return;
  msg::ModelUpdate u;
  std::string writer;
  // No request is open between steps: whatever comes is unasked, or the late answer to a
  // request already trained locally.
  while (models_->Take(u, writer)) {
    if (NoNewerThanHeld(u)) continue;
    RefuseModel(u, writer, Status::InvalidArgument(fmt::format("model update version {} (request {}): no request of this agent is open",
                                                              u.version(), u.request_id())));
  }
}

std::optional<learning::QModel> EdgeAgent::TakeAnswer(const control::RetrainRequest& request) {
  msg::ModelUpdate u;
  std::string writer;
  while (models_->Take(u, writer)) {
    if (NoNewerThanHeld(u)) continue;
    auto model = AcceptModelUpdate(u, request, config_.controller.network);
    if (model.ok()) return std::move(model).value();  // the cycle installs it as the retrain's result
    RefuseModel(u, writer, model.status());
  }
  return std::nullopt;
}

bool EdgeAgent::TakeRefusal(uint64_t request_id) {
  msg::TrainRefusal f;
  bool refused = false;
  while (refusals_->Take(f)) {
    if (f.zone_id() != config_.zone_id || f.request_id() != request_id) continue;
    Log(config_, fmt::format("trainer refused request {}: learning configuration digest {:016x} here, {:016x} there; "
                             "training locally",
                             request_id, f.agent_digest(), f.trainer_digest()));
    refused = true;
  }
  return refused;
}

bool EdgeAgent::Refused(const Status& s) {
  if (s.ok()) return false;
  ++refused_samples_;
  Log(config_, "refused " + s.message());
  return true;
}

void EdgeAgent::InstallModel(learning::QModel model, uint64_t version, int64_t trained_up_to_seq) {
  const std::vector<uint8_t> bytes = learning::EncodeQModel(model);
  cycle_->SetModel(std::move(model), version, trained_up_to_seq);
  if (Status s = registry_->Save({config_.zone_id, version, trained_up_to_seq, bytes}); !s.ok())
    Log(config_, "registry: " + s.message());
}

void EdgeAgent::DrainWatermarks() {
  msg::BookWatermark w;
  while (watermarks_->Take(w)) {
    if (w.zone_id() != config_.zone_id || Refused(dds::CheckReceived(w))) continue;
    const auto& ts = cycle_->transitions();
    const int64_t ours = ts.empty() ? 0 : ts.back().seq;
    // The trainer may hold the transition of a step that was published, then lost in a crash
    // before its commit (it is redone alike), but no more.
    if (w.contiguous_seq() > ours + 1 && fatal_.ok()) {
      fatal_ = Status::Corruption(fmt::format(
          "state dir {}: the trainer's book holds transitions 1..{} of zone {} but this book only {}: book.sqlite was "
          "lost or emptied, and new transitions would reuse numbers the trainer ignores. Restore it, or remove this "
          "zone from the trainer's book",
          config_.state_dir, w.contiguous_seq(), config_.zone_id, ours));
      Log(config_, fatal_.message());
    }
    ResendAfter(w.contiguous_seq());
  }
}

void EdgeAgent::ResendAfter(int64_t contiguous_seq) {
  // Long enough for a loaded trainer to store a resent gap; a resend that was lost goes again after it.
  constexpr auto kResendPatience = std::chrono::seconds(2);
  const auto now = std::chrono::steady_clock::now();
  // Only a whole resend restarts the patience: a damped one that sent just the newest
  // transition must not hold the gap back for good.
  const bool damped = now - resent_at_ < kResendPatience;
  const int64_t from = damped ? std::max(contiguous_seq, resent_through_) + 1 : contiguous_seq + 1;
  const auto& ts = cycle_->transitions();
  auto it = std::lower_bound(ts.begin(), ts.end(), from, [](const control::Transition& t, int64_t seq) { return t.seq < seq; });
  if (it == ts.end()) return;
  for (; it != ts.end(); ++it) PublishTransition(*it);
  resent_through_ = ts.back().seq;
  if (!damped) resent_at_ = now;
}

void EdgeAgent::PublishStatus(const msg::ZoneState& state, const control::Decision& d) {
  const control::CycleStats& st = cycle_->stats();
  msg::AgentStatus s;
  s.zone_id(config_.zone_id);
  s.time_s(clock_.Now());
  s.step(state.step());
  s.indoor_c(state.indoor_c());
  s.indoor_rh_pct(state.indoor_rh_pct());
  s.pmv(d.pmv);
  s.setpoint_c(d.setpoint_c);
  s.source(static_cast<uint8_t>(d.source));
  s.epsilon(d.epsilon);
  s.td_error(d.td_error);
  s.model_version(cycle_->model_version());
  s.last_retrain_time_s(cycle_->last_retrain_time());
  // The comfort guard is nfq's failsafe: both step toward comfort past the limit.
  s.failsafe_active(d.source == control::SetpointSource::kFailsafe || d.source == control::SetpointSource::kGuard);
  s.holding(d.source == control::SetpointSource::kHold);
  s.trainer_reachable(config_.trainer == TrainerMode::kRemote && trainer_reachable_);
  s.rejected_models(rejected_models_);
  s.rejected_readings(static_cast<uint64_t>(st.rejected_readings) + refused_samples_);
  s.book_seq(cycle_->transitions().empty() ? 0 : cycle_->transitions().back().seq);
  s.retrains(st.retrains);
  s.terminal_events(st.terminal_events);
  s.td_squared_sum(st.td_squared_sum);
  s.td_count(st.td_count);
  s.remote_answered(remote_answered_);
  s.remote_refused(remote_refused_);
  s.remote_fallbacks(remote_fallbacks_);
  s.hold_reason(hold_reason_);
  if (home_) s.rejected_commands(home_->rejected_commands());
  if (Status sent = status_->Write(s); !sent.ok()) Log(config_, "status not sent: " + sent.message());
  if (home_) home_->Publish(d, s);
}

void EdgeAgent::HandleState(const msg::ZoneState& state) {
  if (config_.lockstep && state.step() <= last_step_) {
    RepeatAnswer(state.step());
    return;
  }
  if (config_.lockstep) last_step_ = state.step();
  last_state_wall_s_ = env_.wall_clock->UtcSeconds();  // staleness counts from the reading, before its answer
  clock_.Set(config_.lockstep ? state.time_s() : env_.wall_clock->LocalNow());
  const control::Decision d = home_ ? home_->Decide(*cycle_, dds::ToObservation(state), clock_.Now())
                                    : cycle_->Step(dds::ToObservation(state));
  // The cycle installed its retrain's result itself; saving it is ours. No transition follows a
  // retrain within a step, so the last one is what the model was trained up to.
  if (d.retrained) InstallModel(cycle_->model(), cycle_->model_version(), cycle_->transitions().back().seq);
  if (d.input_status.ok()) hold_reason_.clear();
  else if (hold_reason_.empty()) hold_reason_ = d.input_status.message();
  // A safe state (a dead sensor, frost) is what the device does now: AgentStatus says so first.
  if (home_ && !home_->safety_reason().empty())
    hold_reason_ = hold_reason_.empty() ? home_->safety_reason() : home_->safety_reason() + "; " + hold_reason_;
  if (!hold_reason_.empty()) Log(config_, "holding: " + hold_reason_);
  CommitStep(state, d);
  if (config_.lockstep) faults_.At("answer", state.step());
  Answer(state, d);
  last_state_ = state;
}

void EdgeAgent::Answer(const msg::ZoneState& state, const control::Decision& d) {
  if (Status s = setpoints_->Write(dds::ToSetpoint(config_.zone_id, state.step(), d)); !s.ok()) Log(config_, "setpoint not sent: " + s.message());
  PublishStatus(state, d);
}

void EdgeAgent::HoldForStaleReadings() {
  const int64_t now = env_.wall_clock->UtcSeconds();
  const int64_t limit = static_cast<int64_t>(config_.stale_periods) * config_.controller.period_s;
  if (now - last_state_wall_s_ < limit || now - last_hold_wall_s_ < config_.controller.period_s) return;
  last_hold_wall_s_ = now;
  hold_reason_ = fmt::format("no reading for {} s", now - last_state_wall_s_);
  Log(config_, fmt::format("{}: holding {:.1f} C", hold_reason_, cycle_->setpoint_c()));
  control::Decision hold;
  hold.setpoint_c = cycle_->setpoint_c();
  hold.hvac_on = !(home_ && home_->mode() == HvacMode::kOff);  // switched off in Home Assistant: stays off
  hold.source = control::SetpointSource::kHold;
  hold.epsilon = cycle_->epsilon();
  if (Status s = setpoints_->Write(dds::ToSetpoint(config_.zone_id, last_state_.step(), hold)); !s.ok()) Log(config_, "setpoint not sent: " + s.message());
  PublishStatus(last_state_, hold);
}

Status EdgeAgent::Run(const std::atomic<bool>& stop) {
  const int64_t parent = env_.parent_pid();
  // A restart after the last step was committed but before its status went out.
  if (config_.lockstep && last_step_ >= 0) RepeatAnswer(last_step_);
  while (!stop.load()) {
    if (!fatal_.ok()) return fatal_;
    if (config_.exit_with_parent && env_.parent_pid() != parent) {
      Log(config_, "parent process gone: stopping");
      return Status::Ok();
    }
    if (home_ && home_->StatesOverMqtt()) home_->WaitForEvent(std::chrono::milliseconds(50));
    else states_->Wait(std::chrono::milliseconds(50));
    DrainModelUpdates();
    DrainWatermarks();
    if (home_) home_->Poll(env_.wall_clock->UtcSeconds(), config_.lockstep ? clock_.Now() : env_.wall_clock->LocalNow(), *cycle_);
    msg::ZoneState state;
    while (states_->Take(state)) {
      // A house over MQTT is the one source of steps; a ZoneState on DDS is not ours then.
      if (state.zone_id() == config_.zone_id && !(home_ && home_->StatesOverMqtt()) && !Refused(dds::CheckReceived(state)))
        HandleState(WithHomeReadings(state));
    }
    while (home_ && home_->TakeZoneState(state))
      if (!Refused(dds::CheckReceived(state))) HandleState(WithHomeReadings(state));
    if (home_ && home_->DrivesSteps() && home_->StepDue(env_.wall_clock->UtcSeconds())) HandleState(WithHomeReadings(TimerState()));
    if (!config_.lockstep) HoldForStaleReadings();
  }
  return Status::Ok();
}

}  // namespace plugtherm::edge
