// The gradient pass built with -mavx2 (core/CMakeLists.txt, x86-64 hosts only) and called only
// where the processor has AVX2. Not -mfma: a fused multiply-add rounds once where the portable
// pass rounds twice, and the two must give the same bits. Nothing here may instantiate a
// template or inline function that another file instantiates too (mlp_gradient_pass.h): Eigen is
// used through its Packet8f functions only, which no other file can name.
#include "core/learning/mlp_gradient_pass.h"

#include <Eigen/Core>

#if !defined(__AVX2__) || defined(__FMA__)
#error "mlp_gradient_pass_avx2.cc must be compiled with -mavx2 and without -mfma"
#endif

namespace {

// Eigen's tanh on 8 lanes: the same rational approximation, operation for operation, as the
// portable pass's 4 lanes, so each lane rounds alike. Four packets at a time (count is a multiple
// of kBlock): one packet's tanh is a chain of some twenty dependent steps, and one packet after
// another fills the scheduler with steps waiting on their own results; four side by side, which
// GCC interleaves when it schedules before register allocation (core/CMakeLists.txt), keep the
// multipliers busy.
void TanhInPlace(float* x, int count) {
  using Eigen::internal::Packet8f;
  using Eigen::internal::ploadu;
  using Eigen::internal::pstoreu;
  using Eigen::internal::ptanh;
  static_assert(plugtherm::learning::internal::kBlock % 32 == 0);
  for (int i = 0; i < count; i += 32) {
    const Packet8f a = ptanh(ploadu<Packet8f>(x + i)), b = ptanh(ploadu<Packet8f>(x + i + 8));
    const Packet8f c = ptanh(ploadu<Packet8f>(x + i + 16)), d = ptanh(ploadu<Packet8f>(x + i + 24));
    pstoreu(x + i, a);
    pstoreu(x + i + 8, b);
    pstoreu(x + i + 16, c);
    pstoreu(x + i + 24, d);
  }
}

}  // namespace

#include "core/learning/mlp_gradient_kernels.inc"

namespace plugtherm::learning::internal {

void Avx2GradientPass(const GradientPass& pass) { RunGradientPass(pass); }

}  // namespace plugtherm::learning::internal
