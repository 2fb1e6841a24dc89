#include "core/learning/mlp_gradient_pass.h"

#include <Eigen/Core>

namespace {

// Eigen's vectorised tanh (its rational approximation; SSE on x86-64, NEON or scalar on ARM).
void TanhInPlace(float* x, int count) {
  Eigen::Map<Eigen::ArrayXf> z(x, count);
  z = z.tanh();
}

}  // namespace

#include "core/learning/mlp_gradient_kernels.inc"

namespace plugtherm::learning::internal {

void PortableGradientPass(const GradientPass& pass) { RunGradientPass(pass); }

// Asked here, in a file built for every processor, so that nothing AVX2 runs before the answer.
#ifdef PLUGTHERM_AVX2_PASS
bool Avx2PassUsable() {
  __builtin_cpu_init();  // callable from a static initialiser too (a benchmark's registration)
  return __builtin_cpu_supports("avx2");
}
#else
bool Avx2PassUsable() { return false; }
void Avx2GradientPass(const GradientPass& pass) { RunGradientPass(pass); }
#endif

}  // namespace plugtherm::learning::internal
