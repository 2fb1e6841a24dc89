#include "core/learning/q_model.h"

#include <cmath>

namespace plugtherm::learning {
namespace {

// The action input's value: the set-point change in kelvin, so the actions keep their order.
constexpr float kActionCode[kActionCount] = {0.0f, 1.0f, -1.0f};

}  // namespace

FeatureVector SensorFeatures(const StateVector& state) {
  FeatureVector f{};
  for (int i = 0; i < kStateSize; ++i) f[static_cast<size_t>(i)] = state[static_cast<size_t>(i)];
  return f;
}

ActionEncoding ActionEncodingOf(const MlpShape& shape) {
  return shape.outputs == 1 ? ActionEncoding::kActionInput : ActionEncoding::kOutputPerAction;
}

int FeatureCountOf(const MlpShape& shape) {
  return ActionEncodingOf(shape) == ActionEncoding::kActionInput ? shape.inputs - 1 : shape.inputs;
}

MlpShape QNetworkShape(ActionEncoding encoding, std::vector<int> hidden, int features) {
  if (encoding == ActionEncoding::kActionInput) return MlpShape{features + 1, std::move(hidden), 1};
  return MlpShape{features, std::move(hidden), kActionCount};
}

bool IsQNetworkShape(const MlpShape& shape) {
  if (shape.outputs != kActionCount && shape.outputs != 1) return false;
  const int features = FeatureCountOf(shape);
  return features >= kStateSize && features <= kMaxFeatures;
}

QModel::QModel(MlpShape shape)
    : mlp_(std::move(shape)), encoding_(ActionEncodingOf(mlp_.shape())), features_(FeatureCountOf(mlp_.shape())) {
  input_mean_ = Eigen::VectorXf::Zero(mlp_.shape().inputs);
  input_scale_ = Eigen::VectorXf::Ones(mlp_.shape().inputs);
}

void QModel::SetInputScaling(Eigen::VectorXf mean, Eigen::VectorXf scale) {
  input_mean_ = std::move(mean);
  input_scale_ = std::move(scale);
}

void QModel::FitInputScaling(const Eigen::MatrixXf& states) {
  const Eigen::VectorXf mean = states.rowwise().mean();
  for (Eigen::Index i = 0; i < features_; ++i) {
    const float var = (states.row(i).array() - mean[i]).square().mean();
    input_mean_[i] = mean[i];
    input_scale_[i] = var > 1e-8f ? 1.0f / std::sqrt(var) : 1.0f;
  }
}

QValues QModel::Evaluate(const FeatureVector& state) const {
  float in[kMaxFeatures + 1];
  for (int i = 0; i < features_; ++i) in[i] = (state[static_cast<size_t>(i)] - input_mean_[i]) * input_scale_[i];
  QValues q{};
  if (encoding_ == ActionEncoding::kOutputPerAction) {
    mlp_.ForwardOne(in, q.data());
    return q;
  }
  // One output per action code; the features' share of the first layer is summed once.
  mlp_.ForwardOneVaryingLast(in, kActionCode, kActionCount, q.data());
  return q;
}

Eigen::MatrixXf QModel::ScaleStates(const Eigen::MatrixXf& states) const {
  return (states.colwise() - input_mean_.head(features_)).array().colwise() * input_scale_.head(features_).array();
}

Eigen::MatrixXf QModel::EvaluateAll(const Eigen::MatrixXf& states) const {
  Mlp::ForwardBuffers buffers;
  Eigen::MatrixXf outputs, q;
  EvaluateInputs(EvaluationInputs(states), buffers, outputs, q);
  return q;
}

Eigen::MatrixXf QModel::EvaluationInputs(const Eigen::MatrixXf& states) const {
  Eigen::MatrixXf scaled = ScaleStates(states);
  if (encoding_ == ActionEncoding::kOutputPerAction) return scaled;
  const Eigen::Index n = states.cols();
  Eigen::MatrixXf in(features_ + 1, kActionCount * n);
  for (int a = 0; a < kActionCount; ++a) {
    in.block(0, a * n, features_, n) = scaled;
    in.block(features_, a * n, 1, n).setConstant(kActionCode[a]);
  }
  return in;
}

void QModel::EvaluateInputs(const Eigen::MatrixXf& inputs, Mlp::ForwardBuffers& buffers, Eigen::MatrixXf& outputs,
                            Eigen::MatrixXf& q) const {
  if (encoding_ == ActionEncoding::kOutputPerAction) {
    mlp_.Forward(inputs, buffers, q);
    return;
  }
  mlp_.Forward(inputs, buffers, outputs);
  const Eigen::Index n = inputs.cols() / kActionCount;
  q.resize(kActionCount, n);
  for (int a = 0; a < kActionCount; ++a) q.row(a) = outputs.block(0, a * n, 1, n);
}

Eigen::MatrixXf QModel::FitInputs(const Eigen::MatrixXf& states, const std::vector<int>& actions) const {
  const Eigen::MatrixXf scaled = ScaleStates(states);
  if (encoding_ == ActionEncoding::kOutputPerAction) return scaled;
  Eigen::MatrixXf in(features_ + 1, states.cols());
  in.topRows(features_) = scaled;
  for (Eigen::Index j = 0; j < states.cols(); ++j) in(features_, j) = kActionCode[actions[static_cast<size_t>(j)]];
  return in;
}

Eigen::MatrixXf QModel::FitMask(const std::vector<int>& actions) const {
  const auto n = static_cast<Eigen::Index>(actions.size());
  if (encoding_ == ActionEncoding::kActionInput) return Eigen::MatrixXf::Ones(1, n);
  Eigen::MatrixXf mask = Eigen::MatrixXf::Zero(kActionCount, n);
  for (Eigen::Index j = 0; j < n; ++j) mask(actions[static_cast<size_t>(j)], j) = 1.0f;
  return mask;
}

}  // namespace plugtherm::learning
