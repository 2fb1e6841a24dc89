// The Q function of the controller: input standardisation followed by an MLP. Q is expressed in
// "normalised return" units, (1 - gamma) * sum gamma^i c_i, which stays on the scale of one
// standardised cost whatever gamma is.
//
// The network's inputs are features: the 4 sensor values of the state, optionally followed by
// features the controller adds (control/features.h), at most kMaxFeatures in all.
// Two action encodings, told apart by the network's shape:
//   one output per action: inputs = the features, outputs = 3 (keep, +1 C, -1 C);
//   action as an input:    inputs = the features + the set-point change (0, +1, -1), 1 output.
// The second lets the network generalise along the ordered actions: what +1 C does in a state
// is learnt from -1 C and keep there too, which matters when one action is rarely tried.
#pragma once

#include <array>
#include <cstdint>

#include "core/learning/mlp.h"

namespace plugtherm::learning {

inline constexpr int kStateSize = 4;   // outdoor C, solar W/m2, indoor RH %, indoor C
inline constexpr int kMaxFeatures = 8;  // sensor values and added features
inline constexpr int kActionCount = 3;  // keep, +1 C, -1 C
using StateVector = std::array<float, kStateSize>;
// A network's input features; the first feature_count() are used, the rest are zero.
using FeatureVector = std::array<float, kMaxFeatures>;
using QValues = std::array<float, kActionCount>;

// The features of a state that has only the sensor values.
FeatureVector SensorFeatures(const StateVector& state);

enum class ActionEncoding { kOutputPerAction, kActionInput };

// The shape of a network with that encoding, those hidden layers and that many features.
MlpShape QNetworkShape(ActionEncoding encoding, std::vector<int> hidden, int features = kStateSize);
// False for a shape that is neither encoding.
bool IsQNetworkShape(const MlpShape& shape);
// The encoding of a shape that IsQNetworkShape accepts.
ActionEncoding ActionEncodingOf(const MlpShape& shape);
// The number of features of a shape that IsQNetworkShape accepts.
int FeatureCountOf(const MlpShape& shape);

class QModel {
 public:
  // `shape` must satisfy IsQNetworkShape.
  explicit QModel(MlpShape shape = {});

  const Mlp& mlp() const { return mlp_; }
  Mlp& mlp() { return mlp_; }
  ActionEncoding encoding() const { return encoding_; }
  int feature_count() const { return features_; }
  const Eigen::VectorXf& input_mean() const { return input_mean_; }
  const Eigen::VectorXf& input_scale() const { return input_scale_; }
  // One value per network input; the action input of kActionInput is never rescaled.
  void SetInputScaling(Eigen::VectorXf mean, Eigen::VectorXf scale);
  // Sets the scaling of the features to the mean and 1/std of `states` (feature_count() x N).
  void FitInputScaling(const Eigen::MatrixXf& states);

  // Q for every action in one state.
  QValues Evaluate(const FeatureVector& features) const;
  QValues Evaluate(const StateVector& state) const { return Evaluate(SensorFeatures(state)); }
  // Q for every action of a batch of raw feature columns (feature_count() x N): kActionCount x N.
  Eigen::MatrixXf EvaluateAll(const Eigen::MatrixXf& states) const;
  // EvaluateAll in two halves, for a caller that evaluates the same states under changing
  // weights (a retrain's Q iterations): the network inputs of `states`, built once under the
  // current input scaling, then Q from them into `q`, reusing `buffers` and `outputs`. The same
  // bits as EvaluateAll.
  Eigen::MatrixXf EvaluationInputs(const Eigen::MatrixXf& states) const;
  void EvaluateInputs(const Eigen::MatrixXf& inputs, Mlp::ForwardBuffers& buffers, Eigen::MatrixXf& outputs,
                      Eigen::MatrixXf& q) const;

  // What fitting Q(states_j, actions_j) needs: the network inputs for each sample, and a mask
  // (outputs x N) that is 1 where the network's output is that sample's Q.
  Eigen::MatrixXf FitInputs(const Eigen::MatrixXf& states, const std::vector<int>& actions) const;
  Eigen::MatrixXf FitMask(const std::vector<int>& actions) const;

 private:
  Eigen::MatrixXf ScaleStates(const Eigen::MatrixXf& states) const;

  Mlp mlp_;
  ActionEncoding encoding_;
  int features_;
  Eigen::VectorXf input_mean_;
  Eigen::VectorXf input_scale_;  // 1 / std
};

}  // namespace plugtherm::learning
