#include "core/learning/q_model.h"

#include <gtest/gtest.h>

#include "core/util/random.h"

namespace plugtherm::learning {
namespace {

QModel RandomModel(ActionEncoding encoding) {
  QModel m(QNetworkShape(encoding, {6, 5}));
  Random rng(3);
  m.mlp().InitializeRandom(rng);
  Eigen::MatrixXf states(kStateSize, 3);
  states << 5, 10, 15, 0, 300, 600, 40, 50, 60, 19, 22, 25;
  m.FitInputScaling(states);
  return m;
}

TEST(QModel, ShapesOfTheTwoEncodings) {
  EXPECT_TRUE(IsQNetworkShape(QNetworkShape(ActionEncoding::kOutputPerAction, {10, 10})));
  EXPECT_TRUE(IsQNetworkShape(QNetworkShape(ActionEncoding::kActionInput, {10, 10})));
  EXPECT_FALSE(IsQNetworkShape(MlpShape{4, {10}, 1}));
  EXPECT_FALSE(IsQNetworkShape(MlpShape{3, {10}, 3}));  // fewer features than the sensors
  EXPECT_FALSE(IsQNetworkShape(MlpShape{kMaxFeatures + 1, {10}, 3}));
  EXPECT_FALSE(IsQNetworkShape(MlpShape{6, {10}, 2}));
  EXPECT_EQ(FeatureCountOf(QNetworkShape(ActionEncoding::kActionInput, {8}, 6)), 6);
  EXPECT_EQ(QModel(QNetworkShape(ActionEncoding::kActionInput, {8})).encoding(), ActionEncoding::kActionInput);
  EXPECT_EQ(QModel().encoding(), ActionEncoding::kOutputPerAction);
}

class QModelEncoding : public ::testing::TestWithParam<ActionEncoding> {};

TEST_P(QModelEncoding, BatchEvaluationEqualsOneStateAtATime) {
  const QModel m = RandomModel(GetParam());
  Eigen::MatrixXf states(kStateSize, 2);
  states << 7, 12, 100, 0, 45, 55, 21, 23;
  const Eigen::MatrixXf all = m.EvaluateAll(states);
  ASSERT_EQ(all.rows(), kActionCount);
  for (int j = 0; j < 2; ++j) {
    const QValues q = m.Evaluate(StateVector{states(0, j), states(1, j), states(2, j), states(3, j)});
    for (int a = 0; a < kActionCount; ++a) EXPECT_NEAR(all(a, j), q[static_cast<size_t>(a)], 1e-5f);
  }
}

TEST_P(QModelEncoding, FitInputsAndMaskPickTheTakenActionsOutput) {
  const QModel m = RandomModel(GetParam());
  Eigen::MatrixXf states(kStateSize, 3);
  states << 7, 12, 9, 100, 0, 50, 45, 55, 50, 21, 23, 22;
  const std::vector<int> actions = {0, 1, 2};
  const Eigen::MatrixXf out = m.mlp().Forward(m.FitInputs(states, actions));
  const Eigen::MatrixXf mask = m.FitMask(actions);
  const Eigen::MatrixXf all = m.EvaluateAll(states);
  for (int j = 0; j < 3; ++j) {
    EXPECT_FLOAT_EQ(mask.col(j).sum(), 1.0f);
    Eigen::Index row = 0;
    mask.col(j).maxCoeff(&row);
    EXPECT_NEAR(out(row, j), all(actions[static_cast<size_t>(j)], j), 1e-5f);
  }
}

INSTANTIATE_TEST_SUITE_P(Both, QModelEncoding,
                         ::testing::Values(ActionEncoding::kOutputPerAction, ActionEncoding::kActionInput),
                         [](const auto& info) {
                           return info.param == ActionEncoding::kActionInput ? "ActionInput" : "OutputPerAction";
                         });

}  // namespace
}  // namespace plugtherm::learning
