#include "core/learning/mlp.h"

#include "core/learning/mlp_gradient_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace plugtherm::learning {
namespace {

// `floats` zeros in `v`, from a cache line's start: the pass loads and stores its blocks and sums
// as 16- and 32-byte vectors, and one that straddles two lines costs two accesses.
float* ZeroedLineAligned(std::vector<float>& v, size_t floats) {
  constexpr size_t kLine = 64 / sizeof(float);
  v.assign(floats + kLine, 0.0f);
  const auto misalignment = reinterpret_cast<std::uintptr_t>(v.data()) % 64 / sizeof(float);
  return v.data() + (misalignment ? kLine - misalignment : 0);
}

}  // namespace

std::vector<int> MlpShape::Widths() const {
  std::vector<int> w{inputs};
  w.insert(w.end(), hidden.begin(), hidden.end());
  w.push_back(outputs);
  return w;
}

Eigen::Index MlpShape::ParameterCount() const {
  const auto w = Widths();
  Eigen::Index n = 0;
  for (size_t i = 1; i < w.size(); ++i) n += static_cast<Eigen::Index>(w[i]) * (w[i - 1] + 1);
  return n;
}

Mlp::Mlp(MlpShape shape) : shape_(std::move(shape)) {
  const auto w = shape_.Widths();
  Eigen::Index offset = 0;
  for (size_t i = 1; i < w.size(); ++i) {
    LayerView l{offset, offset + static_cast<Eigen::Index>(w[i]) * w[i - 1], w[i - 1], w[i]};
    offset = l.bias_offset + w[i];
    layers_.push_back(l);
  }
  params_ = Eigen::VectorXf::Zero(offset);
}

Eigen::Map<const Eigen::MatrixXf> Mlp::Weights(const LayerView& l) const {
  return {params_.data() + l.weight_offset, l.fan_out, l.fan_in};
}
Eigen::Map<const Eigen::VectorXf> Mlp::Bias(const LayerView& l) const {
  return {params_.data() + l.bias_offset, l.fan_out};
}

void Mlp::InitializeRandom(Random& rng) {
  params_.setZero();
  for (const LayerView& l : layers_) {
    const double limit = 1.0 / std::sqrt(static_cast<double>(l.fan_in));
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(l.fan_in) * l.fan_out; ++i)
      params_[l.weight_offset + i] = static_cast<float>(rng.Uniform(-limit, limit));
  }
}

Eigen::MatrixXf Mlp::Forward(const Eigen::MatrixXf& inputs) const {
  ForwardBuffers buffers;
  Eigen::MatrixXf out;
  Forward(inputs, buffers, out);
  return out;
}

void Mlp::Forward(const Eigen::MatrixXf& inputs, ForwardBuffers& buffers, Eigen::MatrixXf& outputs) const {
  const Eigen::MatrixXf* a = &inputs;
  for (size_t i = 0; i < layers_.size(); ++i) {
    const bool last = i + 1 == layers_.size();
    Eigen::MatrixXf& z = last ? outputs : (i % 2 == 0 ? buffers.even : buffers.odd);
    z.resize(layers_[i].fan_out, inputs.cols());
    z.noalias() = Weights(layers_[i]) * *a;
    z.colwise() += Bias(layers_[i]);
    if (!last) z = z.array().tanh();
    a = &z;
  }
}

void Mlp::ForwardOne(const float* input, float* output) const { ForwardLayers(0, input, output); }

void Mlp::ForwardLayers(size_t first, const float* input, float* output) const {
  float buf[2][kMaxLayerWidth];
  const float* in = input;
  for (size_t i = first; i < layers_.size(); ++i) {
    const LayerView& l = layers_[i];
    const bool last = i + 1 == layers_.size();
    float* out = last ? output : buf[i % 2];
    const float* w = params_.data() + l.weight_offset;
    const float* b = params_.data() + l.bias_offset;
    for (int r = 0; r < l.fan_out; ++r) out[r] = b[r];
    for (int c = 0; c < l.fan_in; ++c) {
      const float x = in[c];
      const float* col = w + static_cast<ptrdiff_t>(c) * l.fan_out;
      for (int r = 0; r < l.fan_out; ++r) out[r] += col[r] * x;
    }
    if (!last)
      for (int r = 0; r < l.fan_out; ++r) out[r] = std::tanh(out[r]);
    in = out;
  }
}

void Mlp::ForwardOneVaryingLast(const float* input, const float* last, int count, float* output) const {
  const LayerView& first = layers_.front();
  const float* w = params_.data() + first.weight_offset;
  float shared[kMaxLayerWidth];
  for (int r = 0; r < first.fan_out; ++r) shared[r] = params_[first.bias_offset + r];
  for (int c = 0; c + 1 < first.fan_in; ++c)
    for (int r = 0; r < first.fan_out; ++r) shared[r] += w[static_cast<ptrdiff_t>(c) * first.fan_out + r] * input[c];
  const float* w_last = w + static_cast<ptrdiff_t>(first.fan_in - 1) * first.fan_out;
  for (int i = 0; i < count; ++i) {
    float* sample_output = output + static_cast<ptrdiff_t>(i) * shape_.outputs;
    float act[kMaxLayerWidth];
    float* out = layers_.size() == 1 ? sample_output : act;
    for (int r = 0; r < first.fan_out; ++r) out[r] = shared[r] + w_last[r] * last[i];
    if (layers_.size() == 1) continue;
    for (int r = 0; r < first.fan_out; ++r) out[r] = std::tanh(out[r]);
    ForwardLayers(1, act, sample_output);
  }
}

bool Mlp::KernelAvailable(Kernel kernel) {
  switch (kernel) {
    case Kernel::kBest:
    case Kernel::kPortable: return true;
    case Kernel::kAvx2: return internal::Avx2PassUsable();
  }
  return false;
}

void Mlp::SquaredErrorGradient(const RowMajorMatrixXf& inputs, const RowMajorMatrixXf& targets,
                               const RowMajorMatrixXf& mask, float scale, Workspace& ws,
                               Eigen::VectorXf& grad, Kernel kernel) const {
  const std::vector<int> widths = shape_.Widths();
  std::vector<size_t> block_offset;
  std::vector<std::ptrdiff_t> weight_offset, bias_offset;
  size_t floats = 0;
  for (int w : widths) {
    block_offset.push_back(floats);
    floats += static_cast<size_t>(w) * internal::kBlock;
  }
  for (const LayerView& l : layers_) {
    weight_offset.push_back(l.weight_offset);
    bias_offset.push_back(l.bias_offset);
  }
  internal::GradientPass pass;
  pass.layers = static_cast<int>(layers_.size());
  pass.widths = widths.data();
  pass.block_offset = block_offset.data();
  pass.weight_offset = weight_offset.data();
  pass.bias_offset = bias_offset.data();
  pass.params = params_.data();
  pass.inputs = inputs.data();
  pass.targets = targets.data();
  pass.mask = mask.data();
  pass.samples = inputs.cols();
  pass.scale = scale;
  pass.activations = ZeroedLineAligned(ws.activations, floats * internal::kMaxStepBlocks);
  pass.deltas = ZeroedLineAligned(ws.deltas, floats * internal::kMaxStepBlocks);
  pass.sums = ZeroedLineAligned(ws.partial_sums, static_cast<size_t>(params_.size()) * internal::kLanes);
  if (kernel == Kernel::kBest) kernel = KernelAvailable(Kernel::kAvx2) ? Kernel::kAvx2 : Kernel::kPortable;
  if (kernel == Kernel::kAvx2 && KernelAvailable(Kernel::kAvx2)) internal::Avx2GradientPass(pass);
  else internal::PortableGradientPass(pass);
  grad.resize(params_.size());
  for (Eigen::Index i = 0; i < grad.size(); ++i) {
    float g = 0;
    for (int q = 0; q < internal::kLanes; ++q) g += pass.sums[i * internal::kLanes + q];
    grad[i] = g;
  }
}

}  // namespace plugtherm::learning
