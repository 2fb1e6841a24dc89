// The loops of one gradient pass (mlp_gradient_pass.h), written once and included by each file
// that compiles them for its instruction set. The including file defines, before it,
//   void TanhInPlace(float* x, int count)  // count a multiple of kBlock
// Everything here has internal linkage, so the two copies never meet at link time.

namespace {

using plugtherm::learning::internal::GradientPass;
using plugtherm::learning::internal::kBlock;
using plugtherm::learning::internal::kLanes;

// A block's row as vectors of the machine's width: GCC's generic vectors, 8 floats in an AVX
// register, 4 in an SSE or NEON one, a plain float on ARMv6. Each lane is computed alone, so
// every width rounds alike; held in named locals, a row stays in registers.
#if defined(__AVX__)
#define PLUGTHERM_LANE_WIDTH 8
#elif defined(__SSE2__) || defined(__ARM_NEON)
#define PLUGTHERM_LANE_WIDTH 4
#else
#define PLUGTHERM_LANE_WIDTH 1
#endif
constexpr int kWidth = PLUGTHERM_LANE_WIDTH;
#if PLUGTHERM_LANE_WIDTH > 1
typedef float Lanes __attribute__((vector_size(kWidth * sizeof(float))));
// The same lanes at any float's address, as the block rows are (may_alias: read through floats too).
typedef float UnalignedLanes __attribute__((vector_size(kWidth * sizeof(float)), aligned(alignof(float)), may_alias));
inline Lanes LoadLanes(const float* p) { return *reinterpret_cast<const UnalignedLanes*>(p); }
inline void StoreLanes(float* p, Lanes l) { *reinterpret_cast<UnalignedLanes*>(p) = l; }
// Every lane x (not x + 0, an addition that turns -0 into +0 and costs a soft-float call in qemu).
inline Lanes Splat(float x) {
  Lanes l;
  for (int i = 0; i < kWidth; ++i) l[i] = x;
  return l;
}
#else
typedef float Lanes;
inline Lanes LoadLanes(const float* p) { return *p; }
inline void StoreLanes(float* p, Lanes l) { *p = l; }
inline Lanes Splat(float x) { return x; }
#endif
static_assert(kLanes % kWidth == 0);
constexpr int kSumVectors = kLanes / kWidth;  // the partial sums of one gradient entry
// A row of kCols samples: one block's, or a step's of several blocks side by side.
template <int kCols>
struct Row {
  static_assert(kCols % kLanes == 0);
  static constexpr int kVectors = kCols / kWidth;
  Lanes v[kVectors];
};
struct Sums {
  Lanes v[kSumVectors];
};
template <int kCols>
inline Row<kCols> LoadRow(const float* p) {
  Row<kCols> r;
  for (int v = 0; v < r.kVectors; ++v) r.v[v] = LoadLanes(p + v * kWidth);
  return r;
}
template <int kCols>
inline void StoreRow(float* p, const Row<kCols>& r) {
  for (int v = 0; v < r.kVectors; ++v) StoreLanes(p + v * kWidth, r.v[v]);
}
inline Sums LoadSums(const float* p) {
  Sums s;
  for (int v = 0; v < kSumVectors; ++v) s.v[v] = LoadLanes(p + v * kWidth);
  return s;
}
inline void StoreSums(float* p, const Sums& s) {
  for (int v = 0; v < kSumVectors; ++v) StoreLanes(p + v * kWidth, s.v[v]);
}

// Blocks carried through the network at once. Two where a two-block row still fits the registers
// with room to spare (8 AVX vectors), one elsewhere. A step of two blocks computes what the two
// blocks would one after the other, operation for operation: every sample's column is its own,
// and a partial sum's lane q still takes the samples j = q mod kLanes in j's order, the first
// block's before the second's. What it saves is overhead: twice the independent add chains in
// every row, and one load and store of a partial sum per two blocks, not per block.
constexpr int kStepBlocks = Row<2 * kBlock>::kVectors <= 8 ? 2 : 1;
static_assert(kStepBlocks <= plugtherm::learning::internal::kMaxStepBlocks);

// A step's rows of width i: block_offset counts one block's floats, a step of two blocks holds
// each row twice as long.
template <int kCols>
inline float* StepRows(float* base, const GradientPass& g, int i) {
  return base + g.block_offset[i] * (kCols / kBlock);
}

// out(r, :) = b[r] + sum_k W(r, k) in(k, :), W column-major (fan_out x fan_in), summed in k's order.
template <int kCols>
inline void AffineBlock(const float* w, const float* b, int fan_in, int fan_out, const float* in, float* out) {
  for (int r = 0; r < fan_out; ++r) {
    Row<kCols> z;
    for (int v = 0; v < z.kVectors; ++v) z.v[v] = Splat(b[r]);
    for (int k = 0; k < fan_in; ++k) {
      const float wk = w[static_cast<std::ptrdiff_t>(k) * fan_out + r];
      const float* a = in + static_cast<std::ptrdiff_t>(k) * kCols;
      for (int v = 0; v < z.kVectors; ++v) z.v[v] += wk * LoadLanes(a + v * kWidth);
    }
    StoreRow(out + static_cast<std::ptrdiff_t>(r) * kCols, z);
  }
}

// The weight gradients of a layer: for every (k, r), sums(k, r)[q] += sum over the step's
// samples j = q mod kLanes, in j's order, of delta(r, j) * a(k, j). One delta row is loaded once
// for all of its fan_in products.
template <int kCols>
inline void AccumulateWeightProducts(const float* delta, const float* a, int fan_in, int fan_out, float* weight_sums) {
  for (int r = 0; r < fan_out; ++r) {
    const Row<kCols> d = LoadRow<kCols>(delta + static_cast<std::ptrdiff_t>(r) * kCols);
    for (int k = 0; k < fan_in; ++k) {
      const float* x = a + static_cast<std::ptrdiff_t>(k) * kCols;
      float* at = weight_sums + (static_cast<std::ptrdiff_t>(k) * fan_out + r) * kLanes;
      Sums s = LoadSums(at);
      for (int v = 0; v < d.kVectors; ++v) s.v[v % kSumVectors] += d.v[v] * LoadLanes(x + v * kWidth);
      StoreSums(at, s);
    }
  }
}
template <int kCols>
inline void AccumulateValues(const float* x, float* sums) {
  const Row<kCols> d = LoadRow<kCols>(x);
  Sums s = LoadSums(sums);
  for (int v = 0; v < d.kVectors; ++v) s.v[v % kSumVectors] += d.v[v];
  StoreSums(sums, s);
}

// below(k, :) = (sum_r W(r, k) delta(r, :)) * (1 - a(k, :)^2): back through W and the tanh whose
// output a is.
template <int kCols>
inline void BackBlock(const float* w, int fan_in, int fan_out, const float* delta, const float* a, float* below) {
  for (int k = 0; k < fan_in; ++k) {
    Row<kCols> s;
    for (int v = 0; v < s.kVectors; ++v) s.v[v] = Lanes{};
    for (int r = 0; r < fan_out; ++r) {
      const float wk = w[static_cast<std::ptrdiff_t>(k) * fan_out + r];
      const float* d = delta + static_cast<std::ptrdiff_t>(r) * kCols;
      for (int v = 0; v < s.kVectors; ++v) s.v[v] += wk * LoadLanes(d + v * kWidth);
    }
    const Row<kCols> ak = LoadRow<kCols>(a + static_cast<std::ptrdiff_t>(k) * kCols);
    for (int v = 0; v < s.kVectors; ++v) s.v[v] *= 1.0f - ak.v[v] * ak.v[v];
    StoreRow(below + static_cast<std::ptrdiff_t>(k) * kCols, s);
  }
}

// The step's samples of one row of a row-major (rows x samples) matrix into `to`, zero after the
// nb there are: whole vectors when the step is full.
template <int kCols>
inline void CopySamples(const float* row, int nb, float* to) {
  if (nb == kCols) StoreRow(to, LoadRow<kCols>(row));
  else for (int j = 0; j < kCols; ++j) to[j] = j < nb ? row[j] : 0.0f;
}

// The step's nb samples' inputs (zero past the batch's end, so those columns contribute nothing),
// forward through every layer.
template <int kCols>
inline void ForwardBlock(const GradientPass& g, std::ptrdiff_t b0, int nb) {
  for (int k = 0; k < g.widths[0]; ++k) {
    CopySamples<kCols>(g.inputs + k * g.samples + b0, nb,
                       StepRows<kCols>(g.activations, g, 0) + static_cast<size_t>(k) * kCols);
  }
  for (int i = 0; i < g.layers; ++i) {
    float* out = StepRows<kCols>(g.activations, g, i + 1);
    AffineBlock<kCols>(g.params + g.weight_offset[i], g.params + g.bias_offset[i], g.widths[i], g.widths[i + 1],
                       StepRows<kCols>(g.activations, g, i), out);
    if (i + 1 < g.layers) TanhInPlace(out, g.widths[i + 1] * kCols);
  }
}

// dy(o, :) = scale * mask(o, :) * (y(o, :) - target(o, :)) for the step's samples, zero past the
// batch's end: whole vectors, the same operations per sample as one at a time.
template <int kCols>
inline void OutputErrorBlock(const GradientPass& g, std::ptrdiff_t b0, int nb, const float* y, float* dy) {
  const int outputs = g.widths[g.layers];
  const Lanes scale = Splat(g.scale);
  alignas(64) float target[kCols], mask[kCols];
  for (int o = 0; o < outputs; ++o) {
    CopySamples<kCols>(g.targets + o * g.samples + b0, nb, target);
    CopySamples<kCols>(g.mask + o * g.samples + b0, nb, mask);
    const Row<kCols> yo = LoadRow<kCols>(y + static_cast<size_t>(o) * kCols);
    const Row<kCols> t = LoadRow<kCols>(target), m = LoadRow<kCols>(mask);
    Row<kCols> d;
    for (int v = 0; v < d.kVectors; ++v) d.v[v] = scale * m.v[v] * (yo.v[v] - t.v[v]);
    float* out = dy + static_cast<size_t>(o) * kCols;
    StoreRow(out, d);
    for (int j = nb; j < kCols; ++j) out[j] = 0.0f;  // +0 exactly, whatever y holds there
  }
}

// The output error of the step's samples, then back through every layer into the sums.
template <int kCols>
inline void BackwardBlock(const GradientPass& g, std::ptrdiff_t b0, int nb) {
  OutputErrorBlock<kCols>(g, b0, nb, StepRows<kCols>(g.activations, g, g.layers),
                          StepRows<kCols>(g.deltas, g, g.layers));
  for (int i = g.layers; i-- > 0;) {
    const int fan_in = g.widths[i], fan_out = g.widths[i + 1];
    const float* a = StepRows<kCols>(g.activations, g, i);
    const float* d = StepRows<kCols>(g.deltas, g, i + 1);
    AccumulateWeightProducts<kCols>(d, a, fan_in, fan_out, g.sums + g.weight_offset[i] * kLanes);
    for (int r = 0; r < fan_out; ++r)
      AccumulateValues<kCols>(d + static_cast<size_t>(r) * kCols, g.sums + (g.bias_offset[i] + r) * kLanes);
    if (i > 0)
      BackBlock<kCols>(g.params + g.weight_offset[i], fan_in, fan_out, d, a, StepRows<kCols>(g.deltas, g, i));
  }
}

template <int kCols>
inline void Step(const GradientPass& g, std::ptrdiff_t b0) {
  const int nb = static_cast<int>(g.samples - b0 < kCols ? g.samples - b0 : kCols);
  ForwardBlock<kCols>(g, b0, nb);
  BackwardBlock<kCols>(g, b0, nb);
}

// Steps of kStepBlocks blocks while more than kStepBlocks - 1 blocks' samples are left (the last
// of them may end inside its last block), then single blocks: the columns, and the padding after
// the batch's end, are those of one block at a time.
inline void RunGradientPass(const GradientPass& g) {
  constexpr int kWide = kStepBlocks * kBlock;
  std::ptrdiff_t b0 = 0;
  if constexpr (kStepBlocks > 1)
    for (; g.samples - b0 > kBlock * (kStepBlocks - 1); b0 += kWide) Step<kWide>(g, b0);
  for (; b0 < g.samples; b0 += kBlock) Step<kBlock>(g, b0);
}

}  // namespace
