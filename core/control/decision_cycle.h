// The paper's per-step controller (section 4) as one component:
//   evaluate the last action -> update the scalers and the Transitions Book -> TD error ->
//   regulate epsilon -> retrain when due (first occupied step of a day, or a terminal cost) ->
//   failsafe after a terminal cost, otherwise epsilon-greedy on Q.
//
// Time comes from the injected clock; all randomness from ControllerConfig::seed. Step never
// throws and never returns a set-point outside the bounds: a reading that is non-finite or
// physically impossible yields a "hold" decision that keeps the last set-point and names the
// problem in Decision::input_status, and the pending transition is dropped, not learned from.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/action_selector.h"
#include "core/control/controller_config.h"
#include "core/control/cost_model.h"
#include "core/control/response_model.h"
#include "core/control/retrainer.h"
#include "core/control/reversal_hold.h"
#include "core/control/transition.h"
#include "core/learning/q_model.h"
#include "core/storage/transitions_book.h"
#include "core/util/clock.h"
#include "core/util/random.h"
#include "core/util/state_record.h"

namespace plugtherm::control {

struct Observation {
  double outdoor_c = 0;
  double solar_w_m2 = 0;      // global horizontal
  double indoor_rh_pct = 50;
  double indoor_c = 21;
  double mean_radiant_c = std::numeric_limits<double>::quiet_NaN();  // NaN: not measured
  double energy_kwh = 0;      // HVAC electricity since the previous observation
  // Someone is at home, as a presence sensor says: it wins over the schedule (occupancy).
  // Empty: no sensor, or it does not know; the schedule decides.
  std::optional<bool> present;
  // What the device did in the step just ended, as it reports it (a heat pump's or valve's
  // running state): true cooling, false heating; empty idle or not reported. The rule's cheap
  // side follows the last direction reported (a heat pump that both heats and cools may cool on
  // a sunny winter noon), else the calendar (action_selector.h, RuleTarget).
  std::optional<bool> cooling;
};

struct Decision {
  double setpoint_c = 0;
  bool hvac_on = false;
  SetpointSource source = SetpointSource::kUnoccupied;
  Action action = Action::kKeep;
  double pmv = std::numeric_limits<double>::quiet_NaN();
  double epsilon = 1;
  double td_error = std::numeric_limits<double>::quiet_NaN();  // of the transition just closed
  bool transition_recorded = false;
  bool terminal = false;
  bool retrained = false;
  Status input_status;    // why a reading was refused
  Status storage_status;  // a failed book write (the transition is kept in memory and written with the next one)
};

struct CycleStats {
  int64_t decisions = 0;
  int64_t retrains = 0;
  int64_t terminal_events = 0;
  int64_t rejected_readings = 0;
  double td_squared_sum = 0;
  int64_t td_count = 0;
  double MeanSquaredTd() const { return td_count ? td_squared_sum / static_cast<double>(td_count) : 0.0; }
};

class DecisionCycle {
 public:
  struct Options {
    // Null: the embedded NFQ trainer. Not owned; must outlive the cycle.
    Retrainer* retrainer = nullptr;
    // With a non-empty book: retrain at once to rebuild the model (false when the caller
    // restores the last accepted model itself, as the edge agent does from its registry).
    bool retrain_on_open = true;
    // Called with every transition recorded (the edge agent publishes them).
    std::function<void(const Transition&)> on_transition;
    // False: Step records transitions in memory only, and the caller commits each one to the
    // book itself, in one transaction with SaveState() (the edge agent's write-ahead).
    bool append_to_book = true;
  };

  // `book` may be null (nothing persisted); otherwise the cycle continues that zone's book:
  // sequence numbers, scalers and (by an immediate retrain) the model.
  static Result<std::unique_ptr<DecisionCycle>> Create(ControllerConfig config, std::string zone_id,
                                                       storage::TransitionsBook* book, const Clock* clock,
                                                       Options options);
  static Result<std::unique_ptr<DecisionCycle>> Create(ControllerConfig config, std::string zone_id,
                                                       storage::TransitionsBook* book, const Clock* clock) {
    return Create(std::move(config), std::move(zone_id), book, clock, Options{});
  }

  Decision Step(const Observation& obs) { return StepWith(obs, std::nullopt); }
  // A step whose set-point a person chose (a manual target, or the device left to them): the
  // step is evaluated and recorded like any other, but its transition is marked manual, so it
  // is kept in the book and never learnt from as one of the policy's actions. The set-point is
  // clamped to the bounds and becomes the one the policy continues from.
  Decision StepManual(const Observation& obs, double setpoint_c) { return StepWith(obs, setpoint_c); }
  // A new trade-off from now on: the running cost model keeps its scalers (costs are always
  // recomputed from raw energy and PMV), and the next occupied step retrains with it.
  Status SetTradeoff(double tradeoff);

  const learning::QModel& model() const { return model_; }
  const learning::TargetFrame& target_frame() const { return target_frame_; }
  // Replaces the model (a validated ModelUpdate, or the registry's model after a restart), trained
  // on this zone's transitions 1..trained_up_to_seq (0: untrained). TD errors are measured from
  // then on against the targets it was trained toward, centred and clamped as that batch was.
  void SetModel(learning::QModel model, uint64_t version, int64_t trained_up_to_seq);
  uint64_t model_version() const { return model_version_; }
  int64_t model_trained_up_to_seq() const { return model_trained_up_to_seq_; }
  LocalSeconds last_retrain_time() const { return last_retrain_time_; }
  const CycleStats& stats() const { return stats_; }
  double epsilon() const { return epsilon_.epsilon(); }
  double setpoint_c() const { return setpoint_c_; }
  const std::vector<Transition>& transitions() const { return transitions_; }
  const ControllerConfig& config() const { return config_; }
  const ResponseModel& response_model() const { return response_; }
  // The PMV offset of the rule's target learnt from the occupants' manual changes.
  double preference() const { return preference_; }

  // Everything the cycle would otherwise lose in a crash, beside its book and its model: the
  // pending decision, exploration, the random generator, counters, the guard's hold and the
  // retrain day. A cycle created on the same book, given this record and then (when
  // model_version() is not 0) that version's model, continues bit for bit as this one would.
  StateRecord SaveState() const;
  // Corruption, naming the field, for a damaged record or one that does not follow the book
  // (its next sequence number is not the book's last + 1); the cycle is then unchanged.
  Status RestoreState(const StateRecord& r);

 private:
  struct Pending {
    LocalSeconds time;
    learning::StateVector state;
    learning::FeatureVector features;
    Action action;
    double pmv;
    double setpoint_c;
    SetpointSource source;  // kManual: the set-point was a person's
    bool manual() const { return source == SetpointSource::kManual; }
    // Q of `features` as the decision computed it, under model generation `generation`: the TD
    // error reuses it while the model is unchanged (the same bits, one evaluation fewer a step).
    // Not saved: a restored pending step evaluates again.
    std::optional<learning::QValues> q;
    uint64_t generation = 0;
  };

  DecisionCycle(ControllerConfig config, std::string zone_id, storage::TransitionsBook* book, const Clock* clock,
                Options options);
  Decision StepWith(const Observation& obs, std::optional<double> manual_setpoint_c);
  Status Validate(const Observation& obs) const;
  // The presence sensor when it knows, else the schedule.
  bool Occupied(LocalSeconds t, const Observation& obs) const;
  // Appends t to the book after any transitions it refused before, all in one transaction.
  Status Persist(const Transition& t);
  // Closes the pending transition with obs as its next state; returns whether it was terminal.
  // q_next: the current model's Q at `next`, which the caller also decides with.
  bool ClosePending(const learning::StateVector& next, const learning::QValues& q_next, double next_pmv,
                    const Observation& obs, Decision& d);
  // Refits the model to the whole book; false when there is too little data yet.
  bool Retrain();
  ControllerConfig config_;
  std::string zone_id_;
  storage::TransitionsBook* book_;
  const Clock* clock_;
  Random rng_;
  Options options_;
  EmbeddedRetrainer embedded_;
  learning::QModel model_;
  learning::TargetFrame target_frame_;  // of the batch model_ was trained on
  bool model_trained_ = false;
  uint64_t model_version_ = 0;
  uint64_t model_generation_ = 0;  // counts SetModel calls (Pending::q)
  std::optional<bool> last_cooling_;  // Observation::cooling, the last one that was not empty
  int64_t model_trained_up_to_seq_ = 0;
  uint64_t retrain_requests_ = 0;
  LocalSeconds last_retrain_time_ = 0;
  CostModel cost_;
  learning::VdbeEpsilon epsilon_;
  std::vector<Transition> transitions_;
  std::vector<Transition> unwritten_;  // closed, but the book refused them (a full disk): written first next time
  int64_t next_seq_ = 1;
  int64_t last_trained_day_ = std::numeric_limits<int64_t>::min();
  std::optional<Pending> pending_;
  LocalSeconds guard_hold_until_ = std::numeric_limits<LocalSeconds>::min();
  Action guard_away_ = Action::kKeep;  // the move the guard's hold forbids
  double setpoint_c_;
  ResponseModel response_;  // refitted with every retrain, on the same transitions
  double preference_ = 0;   // LearnedPreference of the book, updated at each manual change
  MoveMemory moves_;        // of the book, for the reversal hold
  CycleStats stats_;
};

}  // namespace plugtherm::control
