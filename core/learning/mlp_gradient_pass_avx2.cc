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
// portable pass's 4 lanes, so each lane rounds alike.
void TanhInPlace(float* x, int count) {
  using Eigen::internal::Packet8f;
  for (int i = 0; i < count; i += 8)
    Eigen::internal::pstoreu(x + i, Eigen::internal::ptanh(Eigen::internal::ploadu<Packet8f>(x + i)));
}

}  // namespace

#include "core/learning/mlp_gradient_kernels.inc"

namespace plugtherm::learning::internal {

void Avx2GradientPass(const GradientPass& pass) { RunGradientPass(pass); }

}  // namespace plugtherm::learning::internal
