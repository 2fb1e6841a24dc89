#include "core/learning/mlp.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <vector>

namespace plugtherm::learning {
namespace {

TEST(Mlp, ParameterCountMatchesShape) {
  MlpShape s{4, {10, 10}, 3};
  EXPECT_EQ(s.ParameterCount(), 10 * 5 + 10 * 11 + 3 * 11);
  EXPECT_EQ(Mlp(s).parameters().size(), s.ParameterCount());
}

TEST(Mlp, ForwardOneEqualsBatchedForward) {
  Mlp mlp(MlpShape{4, {7, 5}, 3});
  Random rng(3);
  mlp.InitializeRandom(rng);
  Eigen::MatrixXf x = Eigen::MatrixXf::Random(4, 6);
  const Eigen::MatrixXf y = mlp.Forward(x);
  for (int j = 0; j < 6; ++j) {
    float out[3];
    mlp.ForwardOne(x.col(j).data(), out);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out[i], y(i, j), 1e-5f);
  }
}

// The widest layers the controller's settings allow (fuzzing found [39, 84] overflowing a
// 64-wide stack buffer).
TEST(Mlp, ForwardOneEqualsBatchedForwardAtTheWidestLayers) {
  Mlp mlp(MlpShape{6, {kMaxLayerWidth, kMaxLayerWidth}, 3});
  Random rng(4);
  mlp.InitializeRandom(rng);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(6, 3);
  const Eigen::MatrixXf y = mlp.Forward(x);
  for (int j = 0; j < 3; ++j) {
    float out[3] = {NAN, NAN, NAN};
    mlp.ForwardOne(x.col(j).data(), out);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out[i], y(i, j), 1e-4f);
  }
}

// 37 samples: one whole block, one partial, so the padding of the last block is exercised; a
// mask that drops some outputs, as the output-per-action networks train only the taken action.
TEST(Mlp, SquaredErrorGradientMatchesFiniteDifferences) {
  Mlp mlp(MlpShape{4, {6, 5}, 3});
  Random rng(11);
  mlp.InitializeRandom(rng);
  const int n = 37;
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(4, n);
  const Eigen::MatrixXf target = Eigen::MatrixXf::Random(3, n);
  Eigen::MatrixXf mask = Eigen::MatrixXf::Zero(3, n);
  for (int j = 0; j < n; ++j) mask(j % 3, j) = 1.0f;
  mask(1, n - 1) = 1.0f;
  const float scale = 1.0f / n;
  auto loss = [&] {
    return 0.5 * scale * (mlp.Forward(x) - target).cwiseProduct(mask).squaredNorm();
  };
  Mlp::Workspace ws;
  Eigen::VectorXf grad;
  mlp.SquaredErrorGradient(x, target, mask, scale, ws, grad);
  ASSERT_EQ(grad.size(), mlp.parameters().size());
  const float h = 1e-2f;
  for (Eigen::Index i = 0; i < grad.size(); ++i) {
    const float saved = mlp.parameters()[i];
    mlp.parameters()[i] = saved + h;
    const double up = loss();
    mlp.parameters()[i] = saved - h;
    const double down = loss();
    mlp.parameters()[i] = saved;
    EXPECT_NEAR(grad[i], (up - down) / (2 * h), 2e-4 + 2e-2 * std::abs(grad[i])) << "parameter " << i;
  }
}

// A masked output's error must not reach any weight: only the unmasked output's row changes.
TEST(Mlp, SquaredErrorGradientIgnoresMaskedOutputs) {
  Mlp mlp(MlpShape{2, {4}, 2});
  Random rng(5);
  mlp.InitializeRandom(rng);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(2, 40);
  Eigen::MatrixXf target = Eigen::MatrixXf::Random(2, 40);
  Eigen::MatrixXf mask = Eigen::MatrixXf::Zero(2, 40);
  mask.row(0).setOnes();
  Mlp::Workspace ws;
  Eigen::VectorXf before, after;
  mlp.SquaredErrorGradient(x, target, mask, 1.0f, ws, before);
  target.row(1).array() += 100.0f;
  mlp.SquaredErrorGradient(x, target, mask, 1.0f, ws, after);
  EXPECT_EQ(before, after);
}

// The AVX2 pass must give the portable pass's bits (mlp.h: a model trained on the gateway equals
// the one the Pi would train): both shapes the presets use, a mask with holes, and batches that
// end inside a lone block (13), inside a step of two blocks (45, 1013) and on a step's edge (96:
// the AVX2 pass takes two blocks at a time, the portable one one).
TEST(Mlp, EveryKernelGivesTheSameBits) {
  if (!Mlp::KernelAvailable(Mlp::Kernel::kAvx2)) GTEST_SKIP() << "no AVX2 pass on this machine";
  for (const MlpShape& shape : {MlpShape{4, {10, 10}, 3}, MlpShape{8, {10, 10}, 1}, MlpShape{5, {17}, 2}})
    for (const int n : {13, 45, 96, 1000 + 13}) {
      Mlp mlp(shape);
      Random rng(11);
      mlp.InitializeRandom(rng);
      const Mlp::RowMajorMatrixXf x = Eigen::MatrixXf::Random(shape.inputs, n) * 3.0f;
      const Mlp::RowMajorMatrixXf target = Eigen::MatrixXf::Random(shape.outputs, n);
      const Mlp::RowMajorMatrixXf mask = (Eigen::MatrixXf::Random(shape.outputs, n).array() > 0).cast<float>();
      const float scale = 1.0f / static_cast<float>(n);
      Mlp::Workspace ws;
      Eigen::VectorXf portable, avx2;
      mlp.SquaredErrorGradient(x, target, mask, scale, ws, portable, Mlp::Kernel::kPortable);
      mlp.SquaredErrorGradient(x, target, mask, scale, ws, avx2, Mlp::Kernel::kAvx2);
      ASSERT_EQ(portable.size(), avx2.size());
      for (Eigen::Index i = 0; i < portable.size(); ++i)
        EXPECT_EQ(std::bit_cast<uint32_t>(portable[i]), std::bit_cast<uint32_t>(avx2[i]))
            << n << " samples, parameter " << i;
    }
}

// The action-as-input network's three Q values share the features' part of the first layer; each
// must still be ForwardOne's value, bit for bit (a decision and its replay agree).
TEST(Mlp, ForwardOneVaryingLastGivesForwardOnesBits) {
  for (const MlpShape& shape : {MlpShape{8, {10, 10}, 1}, MlpShape{5, {}, 2}, MlpShape{3, {7}, 3}}) {
    Mlp mlp(shape);
    Random rng(21);
    mlp.InitializeRandom(rng);
    const Eigen::VectorXf x = Eigen::VectorXf::Random(shape.inputs) * 2.0f;
    const float last[] = {0.0f, 1.0f, -1.0f, 0.37f};
    std::vector<float> varying(4 * static_cast<size_t>(shape.outputs));
    mlp.ForwardOneVaryingLast(x.data(), last, 4, varying.data());
    for (int i = 0; i < 4; ++i) {
      Eigen::VectorXf in = x;
      in[shape.inputs - 1] = last[i];
      std::vector<float> one(static_cast<size_t>(shape.outputs));
      mlp.ForwardOne(in.data(), one.data());
      for (int o = 0; o < shape.outputs; ++o)
        EXPECT_EQ(std::bit_cast<uint32_t>(one[static_cast<size_t>(o)]),
                  std::bit_cast<uint32_t>(varying[static_cast<size_t>(i * shape.outputs + o)]))
            << "sample " << i << " output " << o;
    }
  }
}

TEST(Mlp, SameSeedSameWeights) {
  Mlp a(MlpShape{}), b(MlpShape{});
  Random r1(42), r2(42), r3(43);
  a.InitializeRandom(r1);
  b.InitializeRandom(r2);
  EXPECT_EQ(a.parameters(), b.parameters());
  b.InitializeRandom(r3);
  EXPECT_NE(a.parameters(), b.parameters());
}

}  // namespace
}  // namespace plugtherm::learning
