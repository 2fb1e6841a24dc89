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
constexpr int kRowVectors = kBlock / kWidth;
constexpr int kSumVectors = kLanes / kWidth;  // the partial sums of one gradient entry
struct Row {
  Lanes v[kRowVectors];
};
struct Sums {
  Lanes v[kSumVectors];
};
inline Row LoadRow(const float* p) {
  Row r;
  for (int v = 0; v < kRowVectors; ++v) r.v[v] = LoadLanes(p + v * kWidth);
  return r;
}
inline void StoreRow(float* p, const Row& r) {
  for (int v = 0; v < kRowVectors; ++v) StoreLanes(p + v * kWidth, r.v[v]);
}
inline Sums LoadSums(const float* p) {
  Sums s;
  for (int v = 0; v < kSumVectors; ++v) s.v[v] = LoadLanes(p + v * kWidth);
  return s;
}
inline void StoreSums(float* p, const Sums& s) {
  for (int v = 0; v < kSumVectors; ++v) StoreLanes(p + v * kWidth, s.v[v]);
}

// out(r, :) = b[r] + sum_k W(r, k) in(k, :), W column-major (fan_out x fan_in), summed in k's order.
inline void AffineBlock(const float* w, const float* b, int fan_in, int fan_out, const float* in, float* out) {
  for (int r = 0; r < fan_out; ++r) {
    Row z;
    for (int v = 0; v < kRowVectors; ++v) z.v[v] = Splat(b[r]);
    for (int k = 0; k < fan_in; ++k) {
      const float wk = w[static_cast<std::ptrdiff_t>(k) * fan_out + r];
      const float* a = in + static_cast<std::ptrdiff_t>(k) * kBlock;
      for (int v = 0; v < kRowVectors; ++v) z.v[v] += wk * LoadLanes(a + v * kWidth);
    }
    StoreRow(out + static_cast<std::ptrdiff_t>(r) * kBlock, z);
  }
}

// The weight gradients of a layer: for every (k, r), sums(k, r)[q] += sum over the block's
// samples j = q mod kLanes, in j's order, of delta(r, j) * a(k, j). One delta row is loaded once
// for all of its fan_in products.
inline void AccumulateWeightProducts(const float* delta, const float* a, int fan_in, int fan_out, float* weight_sums) {
  for (int r = 0; r < fan_out; ++r) {
    const Row d = LoadRow(delta + static_cast<std::ptrdiff_t>(r) * kBlock);
    for (int k = 0; k < fan_in; ++k) {
      const float* x = a + static_cast<std::ptrdiff_t>(k) * kBlock;
      float* at = weight_sums + (static_cast<std::ptrdiff_t>(k) * fan_out + r) * kLanes;
      Sums s = LoadSums(at);
      for (int v = 0; v < kRowVectors; ++v) s.v[v % kSumVectors] += d.v[v] * LoadLanes(x + v * kWidth);
      StoreSums(at, s);
    }
  }
}
inline void AccumulateValues(const float* x, float* sums) {
  const Row d = LoadRow(x);
  Sums s = LoadSums(sums);
  for (int v = 0; v < kRowVectors; ++v) s.v[v % kSumVectors] += d.v[v];
  StoreSums(sums, s);
}

// below(k, :) = (sum_r W(r, k) delta(r, :)) * (1 - a(k, :)^2): back through W and the tanh whose
// output a is.
inline void BackBlock(const float* w, int fan_in, int fan_out, const float* delta, const float* a, float* below) {
  for (int k = 0; k < fan_in; ++k) {
    Row s;
    for (int v = 0; v < kRowVectors; ++v) s.v[v] = Lanes{};
    for (int r = 0; r < fan_out; ++r) {
      const float wk = w[static_cast<std::ptrdiff_t>(k) * fan_out + r];
      const float* d = delta + static_cast<std::ptrdiff_t>(r) * kBlock;
      for (int v = 0; v < kRowVectors; ++v) s.v[v] += wk * LoadLanes(d + v * kWidth);
    }
    const Row ak = LoadRow(a + static_cast<std::ptrdiff_t>(k) * kBlock);
    for (int v = 0; v < kRowVectors; ++v) s.v[v] *= 1.0f - ak.v[v] * ak.v[v];
    StoreRow(below + static_cast<std::ptrdiff_t>(k) * kBlock, s);
  }
}

// The samples' inputs into a block (zero past the batch's end, so those columns contribute
// nothing), forward through every layer.
inline void ForwardBlock(const GradientPass& g, std::ptrdiff_t b0, int nb) {
  float* act = g.activations;
  for (int k = 0; k < g.widths[0]; ++k) {
    const float* x = g.inputs + k * g.samples + b0;
    float* a = act + static_cast<size_t>(k) * kBlock;
    for (int j = 0; j < kBlock; ++j) a[j] = j < nb ? x[j] : 0.0f;
  }
  for (int i = 0; i < g.layers; ++i) {
    float* out = act + g.block_offset[i + 1];
    AffineBlock(g.params + g.weight_offset[i], g.params + g.bias_offset[i], g.widths[i], g.widths[i + 1],
                act + g.block_offset[i], out);
    if (i + 1 < g.layers) TanhInPlace(out, g.widths[i + 1] * kBlock);
  }
}

// The output error of a block's samples, then back through every layer into the sums.
inline void BackwardBlock(const GradientPass& g, std::ptrdiff_t b0, int nb) {
  const float* act = g.activations;
  float* del = g.deltas;
  const int outputs = g.widths[g.layers];
  const float* y = act + g.block_offset[g.layers];
  float* dy = del + g.block_offset[g.layers];
  for (int o = 0; o < outputs; ++o)
    for (int j = 0; j < kBlock; ++j) {
      const size_t at = static_cast<size_t>(o) * kBlock + j;
      const std::ptrdiff_t src = (b0 + j) * outputs + o;
      dy[at] = j < nb ? g.scale * g.mask[src] * (y[at] - g.targets[src]) : 0.0f;
    }
  for (int i = g.layers; i-- > 0;) {
    const int fan_in = g.widths[i], fan_out = g.widths[i + 1];
    const float* a = act + g.block_offset[i];
    const float* d = del + g.block_offset[i + 1];
    AccumulateWeightProducts(d, a, fan_in, fan_out, g.sums + g.weight_offset[i] * kLanes);
    for (int r = 0; r < fan_out; ++r)
      AccumulateValues(d + static_cast<size_t>(r) * kBlock, g.sums + (g.bias_offset[i] + r) * kLanes);
    if (i > 0) BackBlock(g.params + g.weight_offset[i], fan_in, fan_out, d, a, del + g.block_offset[i]);
  }
}

inline void RunGradientPass(const GradientPass& g) {
  for (std::ptrdiff_t b0 = 0; b0 < g.samples; b0 += kBlock) {
    const int nb = static_cast<int>(g.samples - b0 < kBlock ? g.samples - b0 : kBlock);
    ForwardBlock(g, b0, nb);
    BackwardBlock(g, b0, nb);
  }
}

}  // namespace
