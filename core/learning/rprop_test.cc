#include "core/learning/rprop.h"

#include <gtest/gtest.h>

#include "core/learning/mlp.h"

namespace plugtherm::learning {
namespace {

TEST(Rprop, StepGrowsWhileSignHoldsAndShrinksOnFlip) {
  Rprop r(1);
  Eigen::VectorXf p(1), g(1);
  p << 0;
  g << 1;
  r.Step(p, g);  // first step: initial 0.1
  EXPECT_NEAR(p[0], -0.1f, 1e-6f);
  r.Step(p, g);  // same sign: 0.12
  EXPECT_NEAR(p[0], -0.22f, 1e-6f);
  g << -1;
  r.Step(p, g);  // flip: step halves to 0.06, update skipped
  EXPECT_NEAR(p[0], -0.22f, 1e-6f);
  r.Step(p, g);  // after a skip, move by the shrunk step
  EXPECT_NEAR(p[0], -0.16f, 1e-6f);
}

TEST(Rprop, FitsASmoothFunction) {
  Mlp mlp(MlpShape{1, {10}, 1});
  Random rng(5);
  mlp.InitializeRandom(rng);
  Eigen::MatrixXf x(1, 50), y(1, 50);
  for (int j = 0; j < 50; ++j) {
    x(0, j) = -2.0f + 4.0f * static_cast<float>(j) / 49.0f;
    y(0, j) = std::sin(x(0, j));
  }
  Rprop rprop(mlp.parameters().size());
  Mlp::Workspace ws;
  Eigen::VectorXf grad;
  for (int e = 0; e < 300; ++e) {
    mlp.SquaredErrorGradient(x, y, Eigen::MatrixXf::Ones(1, 50), 1.0f / 50.0f, ws, grad);
    rprop.Step(mlp.parameters(), grad);
  }
  const double mse = (mlp.Forward(x) - y).squaredNorm() / 50.0;
  EXPECT_LT(mse, 1e-3);
}

}  // namespace
}  // namespace plugtherm::learning
