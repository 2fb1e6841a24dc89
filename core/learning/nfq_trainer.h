// Neural Fitted Q iteration (Riedmiller 2005) over a growing batch of transitions.
//
// Each iteration freezes the current network, computes the Bellman targets of the batch
// (learning/bellman_target.h: centred by the batch's bootstrap bias, clamped to the range a
// normalised return can take), and fits Q(s, a) to them by batch Rprop on the mean squared error of the taken action's
// output. Costs c are standardised costs supplied by the caller (control/training_set.h builds
// them from the raw energy and PMV, so a new trade-off or scaler needs no new data).
#pragma once

#include <vector>

#include "core/learning/q_model.h"
#include "core/learning/rprop.h"
#include "core/util/random.h"

namespace plugtherm::learning {

struct TargetFrame;  // learning/bellman_target.h

struct NfqConfig {
  double gamma = 0.98;
  int iterations = 8;       // Q iterations per retrain
  int epochs = 25;          // Rprop epochs per Q iteration
  // Target of a terminal transition (no bootstrap), in normalised-return units. With
  // terminal_is_cost_held it is the transition's own cost held forever, but at least terminal_q:
  // the failsafe event weighs what its discomfort weighs under the trade-off, so energy-only
  // control accepts failsafe events that comfort-only control avoids. Without it, terminal_q.
  double terminal_q = 1.0;
  bool terminal_is_cost_held = true;
  bool warm_start = true;  // start each retrain from the previous weights
  // Pull of every weight towards zero (added to the gradient). Warm-started retrains otherwise
  // grow the weights without bound (past 90 in a 90-day season) until the tanh units saturate
  // and Q no longer depends on the indoor temperature.
  double weight_decay = 1e-3;
  // Subtract from min_a Q(s', a) its mean excess over the batch's mean cost before each
  // iteration. The min over noisy outputs is biased low and gamma 0.98 multiplies that bias by
  // about 50, which drove Q onto its lower clamp and flattened the action gaps. A constant shift
  // leaves the greedy action unchanged.
  bool center_targets = true;
  RpropConfig rprop;
};

inline constexpr uint8_t kAllActions = (1u << kActionCount) - 1;

struct TrainingSample {
  FeatureVector state{};
  int action = 0;
  FeatureVector next_state{};
  float cost = 0;  // standardised
  bool terminal = false;
  // Bit a set: action a can be taken in next_state (a move past a set-point bound cannot);
  // the bootstrap takes the minimum over these only.
  uint8_t next_actions = kAllActions;
};

struct RetrainStats {
  int samples = 0;
  int iterations = 0;
  int epochs = 0;
};

class NfqTrainer {
 public:
  explicit NfqTrainer(NfqConfig config = {}) : config_(config) {}
  const NfqConfig& config() const { return config_; }

  // Refits `model` to `samples`; sets the model's input scaling from the batch's states.
  // Seeds fresh weights from `rng` unless warm starting from a model that was trained before.
  RetrainStats Retrain(QModel& model, const std::vector<TrainingSample>& samples, Random& rng,
                       bool model_is_trained) const;
  // The centre and clamp range of `samples` under `model` (a model trained on them): the frame of
  // the targets a next iteration would fit, which the decision cycle's TD errors are measured in.
  TargetFrame FrameOf(const QModel& model, const std::vector<TrainingSample>& samples) const;

 private:
  NfqConfig config_;
};

}  // namespace plugtherm::learning
