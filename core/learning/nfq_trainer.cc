#include "core/learning/nfq_trainer.h"

#include "core/learning/bellman_target.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plugtherm::learning {
namespace {

struct Batch {
  Eigen::MatrixXf states, next_states;  // features x N, raw
  std::vector<int> actions;
  Eigen::VectorXf costs;
  std::vector<bool> terminal;
  std::vector<uint8_t> next_actions;
  bool all_next_actions = true;
};

Batch ToBatch(const std::vector<TrainingSample>& samples, int features) {
  const auto n = static_cast<Eigen::Index>(samples.size());
  Batch b{Eigen::MatrixXf(features, n), Eigen::MatrixXf(features, n), std::vector<int>(samples.size()),
          Eigen::VectorXf(n), std::vector<bool>(samples.size()), std::vector<uint8_t>(samples.size()), true};
  for (Eigen::Index j = 0; j < n; ++j) {
    const TrainingSample& s = samples[static_cast<size_t>(j)];
    for (int i = 0; i < features; ++i) {
      b.states(i, j) = s.state[static_cast<size_t>(i)];
      b.next_states(i, j) = s.next_state[static_cast<size_t>(i)];
    }
    b.actions[static_cast<size_t>(j)] = s.action;
    b.costs[j] = s.cost;
    b.terminal[static_cast<size_t>(j)] = s.terminal;
    b.next_actions[static_cast<size_t>(j)] = s.next_actions;
    b.all_next_actions = b.all_next_actions && s.next_actions == kAllActions;
  }
  return b;
}

// min_a Q(s', a) over the actions each next state allows, given Q of every action.
Eigen::VectorXf NextMin(const Eigen::MatrixXf& q, const Batch& batch) {
  if (batch.all_next_actions) return q.colwise().minCoeff().transpose();
  Eigen::VectorXf out(q.cols());
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    float m = std::numeric_limits<float>::infinity();
    for (int a = 0; a < kActionCount; ++a)
      if (batch.next_actions[static_cast<size_t>(j)] & (1u << a)) m = std::min(m, q(a, j));
    out[j] = std::isfinite(m) ? m : q.col(j).minCoeff();
  }
  return out;
}

// The next states' Q under the model's current weights, once per Q iteration: the network
// inputs are built once per retrain (the input scaling is fitted before the iterations) and the
// buffers are reused, so an iteration allocates nothing of the batch's size.
class NextStateQ {
 public:
  NextStateQ(const QModel& model, const Batch& batch) : model_(model), inputs_(model.EvaluationInputs(batch.next_states)) {}
  const Eigen::MatrixXf& Evaluate() {
    model_.EvaluateInputs(inputs_, buffers_, outputs_, q_);
    return q_;
  }

 private:
  const QModel& model_;
  const Eigen::MatrixXf inputs_;
  Mlp::ForwardBuffers buffers_;
  Eigen::MatrixXf outputs_, q_;
};

float BootstrapBias(const Batch& batch, const Eigen::VectorXf& next_min) {
  double next_sum = 0, cost_sum = 0;
  int count = 0;
  for (Eigen::Index j = 0; j < next_min.size(); ++j) {
    if (batch.terminal[static_cast<size_t>(j)]) continue;
    next_sum += next_min[j];
    cost_sum += batch.costs[j];
    ++count;
  }
  return count == 0 ? 0.0f : static_cast<float>((next_sum - cost_sum) / count);
}

}  // namespace

TargetFrame NfqTrainer::FrameOf(const QModel& model, const std::vector<TrainingSample>& samples) const {
  if (samples.empty()) return {};
  const Batch batch = ToBatch(samples, model.feature_count());
  TargetFrame frame = TargetRange(config_, batch.costs.minCoeff(), batch.costs.maxCoeff());
  if (config_.center_targets) frame.centre = BootstrapBias(batch, NextMin(model.EvaluateAll(batch.next_states), batch));
  return frame;
}

RetrainStats NfqTrainer::Retrain(QModel& model, const std::vector<TrainingSample>& samples, Random& rng,
                                 bool model_is_trained) const {
  RetrainStats stats;
  stats.samples = static_cast<int>(samples.size());
  if (samples.empty()) return stats;
  if (!config_.warm_start || !model_is_trained) model.mlp().InitializeRandom(rng);

  const Batch batch = ToBatch(samples, model.feature_count());
  model.FitInputScaling(batch.states);
  const Mlp::RowMajorMatrixXf x = model.FitInputs(batch.states, batch.actions);
  const Mlp::RowMajorMatrixXf mask = model.FitMask(batch.actions);
  const Eigen::Index n = x.cols();
  const float inv_n = 1.0f / static_cast<float>(n);

  Mlp& mlp = model.mlp();
  Rprop rprop(mlp.parameters().size(), config_.rprop);
  Mlp::Workspace ws;
  Eigen::VectorXf gradient;
  Mlp::RowMajorMatrixXf targets(mask.rows(), n);

  // A normalised return is a weighted mean of costs, so no target can lie below the cheapest
  // cost seen or above the terminal value; clamping keeps the bootstrap from running away on
  // extrapolated Q values (without it Q diverged to -2000 in the toy-zone runs).
  const TargetFrame range = TargetRange(config_, batch.costs.minCoeff(), batch.costs.maxCoeff());
  NextStateQ next_q(model, batch);
  for (int it = 0; it < config_.iterations; ++it) {
    const Eigen::VectorXf next_min = NextMin(next_q.Evaluate(), batch);
    TargetFrame frame = range;
    if (config_.center_targets) frame.centre = BootstrapBias(batch, next_min);
    for (Eigen::Index j = 0; j < n; ++j)
      targets.col(j).setConstant(
          BellmanTarget(config_, frame, batch.costs[j], batch.terminal[static_cast<size_t>(j)], next_min[j]));
    rprop.Reset();
    for (int e = 0; e < config_.epochs; ++e) {
      mlp.SquaredErrorGradient(x, targets, mask, inv_n, ws, gradient);
      if (config_.weight_decay > 0) gradient += static_cast<float>(config_.weight_decay) * mlp.parameters();
      rprop.Step(mlp.parameters(), gradient);
      ++stats.epochs;
    }
    ++stats.iterations;
  }
  return stats;
}

}  // namespace plugtherm::learning
