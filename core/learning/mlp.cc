#include "core/learning/mlp.h"

#include <algorithm>
#include <cmath>

namespace plugtherm::learning {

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
  Eigen::MatrixXf a = inputs;
  for (size_t i = 0; i < layers_.size(); ++i) {
    Eigen::MatrixXf z = Weights(layers_[i]) * a;
    z.colwise() += Bias(layers_[i]);
    if (i + 1 < layers_.size()) z = z.array().tanh();
    a = std::move(z);
  }
  return a;
}

void Mlp::ForwardOne(const float* input, float* output) const {
  float buf[2][kMaxLayerWidth];
  const float* in = input;
  for (size_t i = 0; i < layers_.size(); ++i) {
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

namespace {

// Samples a block carries through the network: 32 keep a 10-wide layer's activations in a few
// hundred floats, and a multiple of kLanes.
constexpr int kBlock = 32;
// Partial sums per gradient entry: block contributions are summed lane by lane, which the
// compiler vectorises without reassociating (two 4-wide SSE or NEON registers; scalar on ARMv6).
constexpr int kLanes = 8;
static_assert(kBlock % kLanes == 0);

// Layer `l` of a block: rows are units, each row holds the block's kBlock samples.
struct BlockLayout {
  std::vector<size_t> offset;  // of layer l's first row, in floats
  size_t floats = 0;
  explicit BlockLayout(const std::vector<int>& widths) {
    for (int w : widths) {
      offset.push_back(floats);
      floats += static_cast<size_t>(w) * kBlock;
    }
  }
};

// out(r, :) = b[r] + sum_k W(r, k) in(k, :), W column-major (fan_out x fan_in).
void AffineBlock(const float* w, const float* b, int fan_in, int fan_out, const float* in, float* out) {
  for (int r = 0; r < fan_out; ++r) {
    float z[kBlock];
    for (int j = 0; j < kBlock; ++j) z[j] = b[r];
    for (int k = 0; k < fan_in; ++k) {
      const float wk = w[static_cast<ptrdiff_t>(k) * fan_out + r];
      const float* a = in + static_cast<ptrdiff_t>(k) * kBlock;
      for (int j = 0; j < kBlock; ++j) z[j] += wk * a[j];
    }
    std::copy(z, z + kBlock, out + static_cast<ptrdiff_t>(r) * kBlock);
  }
}

// sums[q] += sum over j = q mod kLanes of x[j] * y[j]. The blocks do not overlap (restrict), so
// the sums stay in registers.
void AccumulateProducts(const float* __restrict x, const float* __restrict y, float* __restrict sums) {
  for (int j = 0; j < kBlock; j += kLanes)
    for (int q = 0; q < kLanes; ++q) sums[q] += x[j + q] * y[j + q];
}
void AccumulateValues(const float* __restrict x, float* __restrict sums) {
  for (int j = 0; j < kBlock; j += kLanes)
    for (int q = 0; q < kLanes; ++q) sums[q] += x[j + q];
}

// below(k, :) = (sum_r W(r, k) delta(r, :)) * (1 - a(k, :)^2): back through W and the tanh whose
// output a is.
void BackBlock(const float* w, int fan_in, int fan_out, const float* delta, const float* a, float* below) {
  for (int k = 0; k < fan_in; ++k) {
    float s[kBlock] = {};
    for (int r = 0; r < fan_out; ++r) {
      const float wk = w[static_cast<ptrdiff_t>(k) * fan_out + r];
      const float* d = delta + static_cast<ptrdiff_t>(r) * kBlock;
      for (int j = 0; j < kBlock; ++j) s[j] += wk * d[j];
    }
    const float* ak = a + static_cast<ptrdiff_t>(k) * kBlock;
    for (int j = 0; j < kBlock; ++j) below[static_cast<ptrdiff_t>(k) * kBlock + j] = s[j] * (1.0f - ak[j] * ak[j]);
  }
}

}  // namespace

void Mlp::SquaredErrorGradient(const RowMajorMatrixXf& inputs, const Eigen::MatrixXf& targets,
                               const Eigen::MatrixXf& mask, float scale, Workspace& ws,
                               Eigen::VectorXf& grad) const {
  const BlockLayout layout(shape_.Widths());
  ws.activations.assign(layout.floats, 0.0f);
  ws.deltas.assign(layout.floats, 0.0f);
  ws.partial_sums.assign(static_cast<size_t>(params_.size()) * kLanes, 0.0f);
  const float* p = params_.data();
  float* sums = ws.partial_sums.data();
  const size_t last = layers_.size();
  const Eigen::Index n = inputs.cols();
  for (Eigen::Index b0 = 0; b0 < n; b0 += kBlock) {
    const int nb = static_cast<int>(std::min<Eigen::Index>(kBlock, n - b0));
    float* act = ws.activations.data();
    float* del = ws.deltas.data();
    // Columns past the batch's end stay zero in the input and in the output delta, so they
    // contribute nothing.
    for (int k = 0; k < shape_.inputs; ++k) {
      const float* x = inputs.data() + static_cast<Eigen::Index>(k) * n + b0;
      float* a = act + static_cast<size_t>(k) * kBlock;
      std::copy(x, x + nb, a);
      std::fill(a + nb, a + kBlock, 0.0f);
    }
    for (size_t i = 0; i < last; ++i) {
      const LayerView& l = layers_[i];
      float* out = act + layout.offset[i + 1];
      AffineBlock(p + l.weight_offset, p + l.bias_offset, l.fan_in, l.fan_out, act + layout.offset[i], out);
      if (i + 1 < last) {
        Eigen::Map<Eigen::ArrayXf> z(out, static_cast<Eigen::Index>(l.fan_out) * kBlock);
        z = z.tanh();
      }
    }
    const float* y = act + layout.offset[last];
    float* dy = del + layout.offset[last];
    for (int o = 0; o < shape_.outputs; ++o)
      for (int j = 0; j < kBlock; ++j) {
        const size_t at = static_cast<size_t>(o) * kBlock + j;
        dy[at] = j < nb ? scale * mask(o, b0 + j) * (y[at] - targets(o, b0 + j)) : 0.0f;
      }
    for (size_t i = last; i-- > 0;) {
      const LayerView& l = layers_[i];
      const float* a = act + layout.offset[i];
      const float* d = del + layout.offset[i + 1];
      for (int k = 0; k < l.fan_in; ++k)
        for (int r = 0; r < l.fan_out; ++r)
          AccumulateProducts(d + static_cast<size_t>(r) * kBlock, a + static_cast<size_t>(k) * kBlock,
                             sums + (l.weight_offset + static_cast<Eigen::Index>(k) * l.fan_out + r) * kLanes);
      for (int r = 0; r < l.fan_out; ++r)
        AccumulateValues(d + static_cast<size_t>(r) * kBlock, sums + (l.bias_offset + r) * kLanes);
      if (i > 0) BackBlock(p + l.weight_offset, l.fan_in, l.fan_out, d, a, del + layout.offset[i]);
    }
  }
  grad.resize(params_.size());
  for (Eigen::Index i = 0; i < grad.size(); ++i) {
    float g = 0;
    for (int q = 0; q < kLanes; ++q) g += sums[i * kLanes + q];
    grad[i] = g;
  }
}

}  // namespace plugtherm::learning
