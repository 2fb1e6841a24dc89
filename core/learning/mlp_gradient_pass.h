// Internal to Mlp: one pass of Mlp::SquaredErrorGradient over a batch, compiled twice (portable,
// and for AVX2 on x86-64). The AVX2 copy is built with -mavx2 in a file of its own, so this
// header holds plain data only: an inline function or template both files instantiated (an
// Eigen matrix's operator(), a std::vector member) would have two definitions, one of them with
// AVX2 instructions, and the linker may keep either for every caller.
#pragma once

#include <cstddef>
#include <cstdint>

namespace plugtherm::learning::internal {

// Samples a block carries through the network: 32 keep a 10-wide layer's activations in a few
// hundred floats, and a multiple of kLanes.
inline constexpr int kBlock = 32;
// Partial sums per gradient entry: block contributions are summed lane by lane, which the
// compiler vectorises without reassociating (one 8-wide AVX register, two 4-wide SSE or NEON
// registers, scalar on ARMv6).
inline constexpr int kLanes = 8;
static_assert(kBlock % kLanes == 0);
// Blocks a pass may carry through the network at once, side by side (the AVX2 pass takes two):
// activations and deltas hold that many.
inline constexpr int kMaxStepBlocks = 2;

struct GradientPass {
  int layers = 0;
  const int* widths = nullptr;              // layers + 1 widths, input first
  const size_t* block_offset = nullptr;     // of each width's rows in a block, in floats
  const std::ptrdiff_t* weight_offset = nullptr;  // per layer, into params
  const std::ptrdiff_t* bias_offset = nullptr;
  const float* params = nullptr;
  const float* inputs = nullptr;   // row-major, inputs x samples
  const float* targets = nullptr;  // row-major, outputs x samples
  const float* mask = nullptr;     // the same
  std::ptrdiff_t samples = 0;
  float scale = 1;
  float* activations = nullptr;    // kMaxStepBlocks blocks of every width
  float* deltas = nullptr;         // the same
  float* sums = nullptr;           // kLanes per parameter, accumulated into
};

void PortableGradientPass(const GradientPass& pass);
// True where the AVX2 pass was built (x86-64) and this processor has AVX2.
bool Avx2PassUsable();
// Only where Avx2PassUsable().
void Avx2GradientPass(const GradientPass& pass);

}  // namespace plugtherm::learning::internal
