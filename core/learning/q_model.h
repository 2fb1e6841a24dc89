// The Q function of the controller: input standardisation followed by an MLP. Q is expressed in
// "normalised return" units, (1 - gamma) * sum gamma^i c_i, which stays on the scale of one
// standardised cost whatever gamma is.
//
// Two action encodings, told apart by the network's shape:
//   one output per action: inputs = the 4 state values, outputs = 3 (keep, +1 C, -1 C);
//   action as an input:    inputs = the 4 state values + the set-point change (0, +1, -1), 1 output.
// The second lets the network generalise along the ordered actions: what +1 C does in a state
// is learnt from -1 C and keep there too, which matters when one action is rarely tried.
#pragma once

#include <array>
#include <cstdint>

#include "core/learning/mlp.h"

namespace plugtherm::learning {

inline constexpr int kStateSize = 4;   // outdoor C, solar W/m2, indoor RH %, indoor C
inline constexpr int kActionCount = 3;  // keep, +1 C, -1 C
using StateVector = std::array<float, kStateSize>;
using QValues = std::array<float, kActionCount>;

enum class ActionEncoding { kOutputPerAction, kActionInput };

// The shape of a network with that encoding and those hidden layers.
MlpShape QNetworkShape(ActionEncoding encoding, std::vector<int> hidden);
// False for a shape that is neither encoding.
bool IsQNetworkShape(const MlpShape& shape);
// The encoding of a shape that IsQNetworkShape accepts.
ActionEncoding ActionEncodingOf(const MlpShape& shape);

class QModel {
 public:
  // `shape` must satisfy IsQNetworkShape.
  explicit QModel(MlpShape shape = {});

  const Mlp& mlp() const { return mlp_; }
  Mlp& mlp() { return mlp_; }
  ActionEncoding encoding() const { return encoding_; }
  const Eigen::VectorXf& input_mean() const { return input_mean_; }
  const Eigen::VectorXf& input_scale() const { return input_scale_; }
  // One value per network input; the action input of kActionInput is never rescaled.
  void SetInputScaling(Eigen::VectorXf mean, Eigen::VectorXf scale);
  // Sets the scaling of the state inputs to the mean and 1/std of `states` (kStateSize x N).
  void FitInputScaling(const Eigen::MatrixXf& states);

  // Q for every action in one state.
  QValues Evaluate(const StateVector& state) const;
  // Q for every action of a batch of raw states (kStateSize x N): kActionCount x N.
  Eigen::MatrixXf EvaluateAll(const Eigen::MatrixXf& states) const;

  // What fitting Q(states_j, actions_j) needs: the network inputs for each sample, and a mask
  // (outputs x N) that is 1 where the network's output is that sample's Q.
  Eigen::MatrixXf FitInputs(const Eigen::MatrixXf& states, const std::vector<int>& actions) const;
  Eigen::MatrixXf FitMask(const std::vector<int>& actions) const;

 private:
  Eigen::MatrixXf ScaleStates(const Eigen::MatrixXf& states) const;

  Mlp mlp_;
  ActionEncoding encoding_;
  Eigen::VectorXf input_mean_;
  Eigen::VectorXf input_scale_;  // 1 / std
};

}  // namespace plugtherm::learning
