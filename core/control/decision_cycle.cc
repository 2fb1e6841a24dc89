#include "core/control/decision_cycle.h"

#include "core/control/occupant_preference.h"

#include <algorithm>
#include <fmt/format.h>

#include "core/control/reading_rules.h"
#include "core/control/training_set.h"
#include "core/control/warm_up.h"

namespace plugtherm::control {
namespace {

// A retrain's seed for fresh weights: seed * stride + up_to_seq. The stride, a prime above any
// book's length, keeps every (seed, up_to_seq) pair on its own seed. Part of the retrain
// contract: the trainer service reproduces a request from the seed it carries.
constexpr uint64_t kRetrainSeedStride = 1000003;

// The in-memory book grows by a year of 10-minute steps at a time, not by doubling: each
// doubling copies the whole book into pages never touched before, each a fault (BM_Decide run
// alone: 2448 -> 1358 faults, 1.43 -> 0.95 us a decision). Reserved pages cost nothing until a
// transition lands on them: a year is 7 MB of address space, resident only as it fills.
constexpr size_t kBookGrowth = 365 * 144;

learning::StateVector ToState(const Observation& o) {
  return {static_cast<float>(o.outdoor_c), static_cast<float>(o.solar_w_m2), static_cast<float>(o.indoor_rh_pct),
          static_cast<float>(o.indoor_c)};
}

int64_t DayIndex(LocalSeconds t) { return t >= 0 ? t / 86400 : (t - 86399) / 86400; }

}  // namespace

DecisionCycle::DecisionCycle(ControllerConfig config, std::string zone_id, storage::TransitionsBook* book,
                             const Clock* clock, Options options)
    : config_(std::move(config)),
      zone_id_(std::move(zone_id)),
      book_(book),
      clock_(clock),
      rng_(config_.seed),
      options_(std::move(options)),
      embedded_(config_),
      model_(config_.network),
      cost_(config_.tradeoff),
      epsilon_(config_.exploration),
      setpoint_c_(config_.bounds.Clamp(config_.initial_setpoint_c)) {
  model_.mlp().InitializeRandom(rng_);
}

Result<std::unique_ptr<DecisionCycle>> DecisionCycle::Create(ControllerConfig config, std::string zone_id,
                                                             storage::TransitionsBook* book, const Clock* clock,
                                                             Options options) {
  if (clock == nullptr) return Status::InvalidArgument("decision cycle: no clock");
  if (Status s = ValidateControllerConfig(config); !s.ok())
    return Status::InvalidArgument("decision cycle: " + s.message());
  std::unique_ptr<DecisionCycle> cycle(
      new DecisionCycle(std::move(config), std::move(zone_id), book, clock, std::move(options)));
  if (book != nullptr) {
    auto loaded = book->Load(cycle->zone_id_);
    if (!loaded.ok()) return loaded.status();
    cycle->transitions_ = std::move(loaded).value();
    cycle->cost_ = ReplayCostModel(cycle->transitions_, cycle->config_.tradeoff);
    cycle->preference_ = LearnedPreference(cycle->config_, cycle->transitions_);
    for (const Transition& t : cycle->transitions_) RememberMove(cycle->moves_, t);
    if (!cycle->transitions_.empty()) {
      cycle->next_seq_ = cycle->transitions_.back().seq + 1;
      cycle->setpoint_c_ = cycle->config_.bounds.Clamp(cycle->transitions_.back().setpoint_c);
      if (cycle->options_.retrain_on_open) cycle->Retrain();
    }
  }
  return cycle;
}

Status DecisionCycle::Validate(const Observation& o) const {
  const std::pair<Reading, double> readings[] = {
      {Reading::kOutdoorC, o.outdoor_c},       {Reading::kSolarWm2, o.solar_w_m2}, {Reading::kIndoorRhPct, o.indoor_rh_pct},
      {Reading::kIndoorC, o.indoor_c},         {Reading::kEnergyKwh, o.energy_kwh},
  };
  for (const auto& [reading, value] : readings)
    if (Status s = CheckReading(reading, value); !s.ok()) return Status::InvalidArgument(fmt::format("zone {}: {}", zone_id_, s.message()));
  // Not measured is allowed (NaN); a measured value must be plausible.
  if (std::isfinite(o.mean_radiant_c) || std::isinf(o.mean_radiant_c))
    if (Status s = CheckReading(Reading::kMeanRadiantC, o.mean_radiant_c); !s.ok())
      return Status::InvalidArgument(fmt::format("zone {}: {}", zone_id_, s.message()));
  return Status::Ok();
}

bool DecisionCycle::Occupied(LocalSeconds t, const Observation& obs) const {
  return obs.present.value_or(config_.IsOccupied(t));
}

Status DecisionCycle::Persist(const Transition& t) {
  unwritten_.push_back(t);
  Status s = unwritten_.size() == 1 ? book_->Append(t) : book_->AppendAll(unwritten_);
  if (s.ok()) unwritten_.clear();
  return s;
}

bool DecisionCycle::ClosePending(const learning::StateVector& next, const learning::QValues& q_next, double next_pmv,
                                 const Observation& obs, Decision& d) {
  const Pending p = *pending_;
  pending_.reset();
  if (clock_->Now() - p.time > static_cast<int64_t>(config_.max_transition_gap_periods) * config_.period_s) return false;

  Transition t;
  t.zone_id = zone_id_;
  t.seq = next_seq_++;
  t.step_time = p.time;
  t.state = p.state;
  t.action = p.action;
  t.next_state = next;
  t.energy_kwh = obs.energy_kwh;
  t.pmv = p.pmv;
  t.next_pmv = next_pmv;
  t.terminal = IsTerminal(p.pmv, next_pmv, config_.comfort_limit);
  t.setpoint_c = p.setpoint_c;
  t.manual = p.manual();
  t.source = p.source;

  cost_.Observe(t.energy_kwh, std::fabs(t.next_pmv));
  RememberMove(moves_, t);
  if (transitions_.size() == transitions_.capacity()) transitions_.reserve(transitions_.size() + kBookGrowth);
  transitions_.push_back(t);
  if (book_ != nullptr && options_.append_to_book) d.storage_status = Persist(t);
  if (options_.on_transition) options_.on_transition(t);
  d.transition_recorded = true;
  if (t.manual) {
    // A person's change teaches what they want; the whole book is read again so the preference
    // stays the one function of it that a restart computes.
    if (transitions_.size() > 1 && ManualChange(&transitions_[transitions_.size() - 2], t) != 0)
      preference_ = LearnedPreference(config_, transitions_);
    return t.terminal;  // no action of ours to evaluate
  }

  const Action next_best = Greedy(q_next, AllowedActions(config_, t.setpoint_c));
  const float cost = static_cast<float>(StepCost(config_, cost_, t.energy_kwh, t.next_pmv));
  const float target = learning::BellmanTarget(config_.nfq, target_frame_, cost, t.terminal && config_.terminals_end_episodes,
                                               q_next[static_cast<size_t>(next_best)]);
  const learning::QValues q_then = p.q && p.generation == model_generation_ ? *p.q : model_.Evaluate(p.features);
  d.td_error = target - q_then[static_cast<size_t>(p.action)];
  epsilon_.Update(d.td_error);
  stats_.td_squared_sum += d.td_error * d.td_error;
  ++stats_.td_count;
  if (t.terminal) ++stats_.terminal_events;
  return t.terminal;
}

void DecisionCycle::SetModel(learning::QModel model, uint64_t version, int64_t trained_up_to_seq) {
  model_ = std::move(model);
  ++model_generation_;
  target_frame_ = TargetFrameOf(config_, model_, transitions_, trained_up_to_seq, config_.tradeoff);
  model_version_ = version;
  model_trained_up_to_seq_ = trained_up_to_seq;
  model_trained_ = true;
  // The response model learns from the same transitions as the network, so a restored or
  // received model brings back the same anticipation.
  if (config_.anticipate) response_ = ResponseModel::Fit(config_, transitions_, trained_up_to_seq);
}

bool DecisionCycle::Retrain() {
  if (static_cast<int>(transitions_.size()) < config_.min_transitions_to_train) return false;
  // The rule alone (pmv-rule) never asks the network; a fit would be work for nothing.
  if (config_.variant == ControllerVariant::kPmvRule) return false;
  RetrainRequest request;
  request.zone_id = zone_id_;
  request.request_id = ++retrain_requests_;
  request.up_to_seq = transitions_.back().seq;
  request.tradeoff = config_.tradeoff;
  request.init_seed = config_.seed * kRetrainSeedStride + static_cast<uint64_t>(request.up_to_seq);
  request.base_version = model_version_;
  request.base_model = model_;
  Retrainer& retrainer = options_.retrainer ? *options_.retrainer : embedded_;
  auto retrained = retrainer.Retrain(request, transitions_);
  if (!retrained.ok()) return false;
  SetModel(std::move(retrained).value(), model_version_ + 1, request.up_to_seq);
  last_retrain_time_ = clock_->Now();
  ++stats_.retrains;
  return true;
}

Status DecisionCycle::SetTradeoff(double tradeoff) {
  if (!(tradeoff >= 0 && tradeoff <= 1)) return Status::InvalidArgument(fmt::format("tradeoff {} outside 0..1", tradeoff));
  config_.tradeoff = tradeoff;
  cost_.set_tradeoff(tradeoff);
  preference_ = LearnedPreference(config_, transitions_);
  last_trained_day_ = std::numeric_limits<int64_t>::min();
  return Status::Ok();
}

Decision DecisionCycle::StepWith(const Observation& obs, std::optional<double> manual_setpoint_c) {
  const LocalSeconds now = clock_->Now();
  if (obs.cooling) last_cooling_ = obs.cooling;
  const bool occupied = Occupied(now, obs);
  // Before occupancy the heat pump warms the rooms to the set-point the day will start from; no
  // move is chosen and no transition recorded (comfort in an empty room teaches nothing). The
  // schedule says when people come: a sensor that says "away" now cannot.
  const bool warming = !occupied && InWarmUp(config_, transitions_, preference_, now);
  if (warming) setpoint_c_ = WarmUpSetpoint(config_, transitions_, setpoint_c_);  // and the day starts from it
  Decision d;
  d.setpoint_c = setpoint_c_;
  d.hvac_on = occupied || warming;
  d.source = occupied ? SetpointSource::kHold : warming ? SetpointSource::kWarmUp : SetpointSource::kUnoccupied;
  d.epsilon = epsilon_.epsilon();

  d.input_status = Validate(obs);
  auto pmv = d.input_status.ok()
                 ? config_.comfort.Pmv(obs.indoor_c, obs.indoor_rh_pct, obs.mean_radiant_c, ToCivil(now).month)
                 : Result<double>(d.input_status);
  if (!pmv.ok()) {
    d.input_status = pmv.status();
    ++stats_.rejected_readings;
    pending_.reset();
    return d;
  }
  d.pmv = *pmv;
  const learning::StateVector state = ToState(obs);
  const learning::FeatureVector features = MakeFeatures(config_.features, state, setpoint_c_, now);

  bool terminal = false;
  // One evaluation serves the pending transition's TD error and this step's decision, unless a
  // retrain replaces the model in between.
  learning::QValues q = model_.Evaluate(features);
  if (pending_) terminal = ClosePending(state, q, d.pmv, obs, d);
  d.terminal = terminal;
  d.epsilon = epsilon_.epsilon();

  const int64_t today = DayIndex(now);
  const bool new_day = occupied && today != last_trained_day_;
  if ((terminal && config_.retrain_on_terminal) || new_day) {
    d.retrained = Retrain();
    if (d.retrained) q = model_.Evaluate(features);
    if (occupied) last_trained_day_ = today;
  }
  if (manual_setpoint_c) {
    setpoint_c_ = config_.bounds.Clamp(*manual_setpoint_c);
    pending_ = Pending{now, state, features, Action::kKeep, d.pmv, setpoint_c_, SetpointSource::kManual, std::nullopt};
    d.setpoint_c = setpoint_c_;
    d.hvac_on = true;
    d.source = SetpointSource::kManual;
    return d;
  }
  if (!occupied) return d;

  SelectorInput in;
  in.q = q;
  in.state = state;
  in.pmv = d.pmv;
  in.setpoint_c = setpoint_c_;
  in.now = now;
  in.book_empty = transitions_.empty();
  if (!transitions_.empty()) in.book_first_time = transitions_.front().step_time;
  in.terminal = terminal;
  in.epsilon = epsilon_.epsilon();
  in.guard_hold_until = guard_hold_until_;
  in.guard_away = guard_away_;
  const ReversalHold reversal = ReversalHoldAt(config_, moves_, now);
  in.reversal_hold_until = reversal.until;
  in.reversal_away = reversal.away;
  in.response = &response_;
  in.preference = preference_;
  in.cooling = last_cooling_;
  const Selection sel = SelectAction(config_, in, rng_);
  if (sel.guard_started) {
    guard_hold_until_ = sel.guard_hold_until;
    guard_away_ = sel.guard_away;
  }
  const Action action = sel.action;
  const SetpointSource source = sel.source;
  setpoint_c_ = ApplyAction(setpoint_c_, action, config_.bounds);
  pending_ = Pending{now, state, features, action, d.pmv, setpoint_c_, source, q, model_generation_};
  ++stats_.decisions;
  d.setpoint_c = setpoint_c_;
  d.source = source;
  d.action = action;
  return d;
}

}  // namespace plugtherm::control

namespace plugtherm::control {

StateRecord DecisionCycle::SaveState() const {
  StateRecord r;
  r.PutText("cycle.rng", rng_.SaveState());
  r.Put("cycle.model_trained", model_trained_);
  r.Put("cycle.model_version", model_version_);
  r.Put("cycle.retrain_requests", retrain_requests_);
  r.Put("cycle.last_retrain_time", static_cast<int64_t>(last_retrain_time_));
  const learning::VdbeEpsilon::State e = epsilon_.state();
  r.Put("cycle.epsilon", e.epsilon);
  r.Put("cycle.epsilon_good", e.good);
  r.Put("cycle.epsilon_updates", e.updates);
  r.Put("cycle.next_seq", next_seq_);
  r.Put("cycle.last_trained_day", last_trained_day_);
  r.Put("cycle.pending", pending_.has_value());
  if (pending_) {
    r.Put("pending.time", static_cast<int64_t>(pending_->time));
    r.PutFloats("pending.state", pending_->state.data(), pending_->state.size());
    r.PutFloats("pending.features", pending_->features.data(), pending_->features.size());
    r.Put("pending.action", static_cast<int>(pending_->action));
    r.Put("pending.pmv", pending_->pmv);
    r.Put("pending.setpoint_c", pending_->setpoint_c);
    r.Put("pending.source", static_cast<int>(pending_->source));
  }
  r.Put("cycle.guard_hold_until", static_cast<int64_t>(guard_hold_until_));
  r.Put("cycle.guard_away", static_cast<int>(guard_away_));
  r.Put("cycle.setpoint_c", setpoint_c_);
  r.Put("cycle.last_direction", last_cooling_ ? (*last_cooling_ ? 1 : 0) : -1);
  r.Put("stats.decisions", stats_.decisions);
  r.Put("stats.retrains", stats_.retrains);
  r.Put("stats.terminal_events", stats_.terminal_events);
  r.Put("stats.rejected_readings", stats_.rejected_readings);
  r.Put("stats.td_squared_sum", stats_.td_squared_sum);
  r.Put("stats.td_count", stats_.td_count);
  return r;
}

namespace {
Status ParseAction(const StateRecord& r, const char* key, Action& out) {
  int a = 0;
  if (Status s = r.Get(key, a); !s.ok()) return s;
  if (a < 0 || a >= learning::kActionCount) return Status::Corruption(fmt::format("state: {} = {} is no action", key, a));
  out = static_cast<Action>(a);
  return Status::Ok();
}
}  // namespace

Status DecisionCycle::RestoreState(const StateRecord& r) {
  // Parsed into copies first, so that a damaged record leaves the cycle as it was.
  std::string rng_text;
  bool trained = false, has_pending = false;
  uint64_t version = 0, requests = 0;
  int64_t last_retrain = 0, next_seq = 0, trained_day = 0, hold_until = 0, pending_time = 0;
  learning::VdbeEpsilon::State e;
  Action away = Action::kKeep;
  double setpoint = 0;
  CycleStats st;
  Pending p{};
  const Status got[] = {
      r.GetText("cycle.rng", rng_text), r.Get("cycle.model_trained", trained), r.Get("cycle.model_version", version),
      r.Get("cycle.retrain_requests", requests), r.Get("cycle.last_retrain_time", last_retrain),
      r.Get("cycle.epsilon", e.epsilon), r.Get("cycle.epsilon_good", e.good), r.Get("cycle.epsilon_updates", e.updates),
      r.Get("cycle.next_seq", next_seq), r.Get("cycle.last_trained_day", trained_day), r.Get("cycle.pending", has_pending),
      r.Get("cycle.guard_hold_until", hold_until), ParseAction(r, "cycle.guard_away", away),
      r.Get("cycle.setpoint_c", setpoint), r.Get("stats.decisions", st.decisions), r.Get("stats.retrains", st.retrains),
      r.Get("stats.terminal_events", st.terminal_events), r.Get("stats.rejected_readings", st.rejected_readings),
      r.Get("stats.td_squared_sum", st.td_squared_sum), r.Get("stats.td_count", st.td_count),
  };
  for (const Status& s : got)
    if (!s.ok()) return s;
  // Records from before directions were kept have none: the calendar's side until the next report.
  int direction = -1;
  if (r.Has("cycle.last_direction"))
    if (Status s = r.Get("cycle.last_direction", direction); !s.ok()) return s;
  if (direction < -1 || direction > 1)
    return Status::Corruption(fmt::format("state: cycle.last_direction = {} is not -1, 0 or 1", direction));
  if (has_pending) {
    const Status pending_got[] = {
        r.Get("pending.time", pending_time), r.GetFloats("pending.state", p.state.data(), p.state.size()),
        r.GetFloats("pending.features", p.features.data(), p.features.size()), ParseAction(r, "pending.action", p.action),
        r.Get("pending.pmv", p.pmv), r.Get("pending.setpoint_c", p.setpoint_c)};
    for (const Status& s : pending_got)
      if (!s.ok()) return s;
    p.time = pending_time;
    // Records from before sources were kept have none: the rule's.
    int source = static_cast<int>(SetpointSource::kRule);
    if (r.Has("pending.source"))
      if (Status s = r.Get("pending.source", source); !s.ok()) return s;
    if (source < 0 || source > static_cast<int>(kLastSetpointSource))
      return Status::Corruption(fmt::format("state: pending.source = {} is no source", source));
    p.source = static_cast<SetpointSource>(source);
  }
  const int64_t book_next = transitions_.empty() ? 1 : transitions_.back().seq + 1;
  if (next_seq != book_next)
    return Status::Corruption(fmt::format("zone {}: the saved state continues at seq {} but the book at seq {}", zone_id_,
                                          next_seq, book_next));
  if (config_.bounds.Clamp(setpoint) != setpoint) return Status::Corruption("state: cycle.setpoint_c outside the bounds");
  Random rng(0);
  if (!rng.RestoreState(rng_text)) return Status::Corruption("state: cycle.rng does not parse");
  rng_ = rng;
  model_trained_ = trained;
  model_version_ = version;
  retrain_requests_ = requests;
  last_retrain_time_ = last_retrain;
  epsilon_.Restore(e);
  next_seq_ = next_seq;
  last_trained_day_ = trained_day;
  pending_.reset();
  if (has_pending) pending_ = p;
  guard_hold_until_ = hold_until;
  guard_away_ = away;
  last_cooling_ = direction < 0 ? std::nullopt : std::optional<bool>(direction == 1);
  setpoint_c_ = setpoint;
  stats_ = st;
  return Status::Ok();
}

}  // namespace plugtherm::control
