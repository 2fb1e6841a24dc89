#include "core/learning/bellman_target.h"

#include <gtest/gtest.h>

#include "core/learning/q_model.h"

namespace plugtherm::learning {
namespace {

NfqConfig Config(double gamma, bool centred) {
  NfqConfig c;
  c.gamma = gamma;
  c.terminal_q = 1.0;
  c.center_targets = centred;
  return c;
}

TEST(BellmanTarget, TheBootstrapIsCentred) {
  const TargetFrame frame{/*centre=*/2, /*lowest=*/-100, /*highest=*/100};
  // 0.5 * 1 + 0.5 * (4 - 2); uncentred it would be 2.5.
  EXPECT_FLOAT_EQ(BellmanTarget(Config(0.5, true), frame, 1, false, 4), 1.5f);
}

TEST(BellmanTarget, TargetsAreClampedToTheBatchRange) {
  const NfqConfig c = Config(0.5, false);
  const TargetFrame frame = TargetRange(c, 0, 0.5f);  // [0, terminal_q]
  EXPECT_FLOAT_EQ(frame.lowest, 0);
  EXPECT_FLOAT_EQ(frame.highest, 1);
  EXPECT_FLOAT_EQ(BellmanTarget(c, frame, 0.5f, false, 100), 1);
  EXPECT_FLOAT_EQ(BellmanTarget(c, frame, 0.5f, false, -100), 0);
  EXPECT_FLOAT_EQ(BellmanTarget(c, frame, 0.5f, false, 0.5f), 0.5f);
}

TEST(BellmanTarget, CentringWidensTheRangeByItsWidth) {
  const TargetFrame frame = TargetRange(Config(0.5, true), 0, 0.5f);
  EXPECT_FLOAT_EQ(frame.lowest, -1);
  EXPECT_FLOAT_EQ(frame.highest, 2);
  EXPECT_FLOAT_EQ(frame.centre, 0);
}

TEST(BellmanTarget, ATerminalHoldsItsCostButAtLeastTerminalQ) {
  NfqConfig c = Config(0.5, true);
  const TargetFrame open{};
  EXPECT_FLOAT_EQ(BellmanTarget(c, open, 3, true, -50), 3);
  EXPECT_FLOAT_EQ(BellmanTarget(c, open, 0.2f, true, -50), 1);
  c.terminal_is_cost_held = false;
  EXPECT_FLOAT_EQ(BellmanTarget(c, open, 3, true, -50), 1);
}

// The frame of a batch: the centre is the mean of min Q(s') - cost over the non-terminal
// samples only, the range spans every cost and terminal_q.
TEST(BellmanTarget, TheTrainersFrameOfABatch) {
  QModel model(QNetworkShape(ActionEncoding::kOutputPerAction, {4}));
  model.mlp().parameters().setZero();
  model.mlp().parameters().tail(kActionCount).setConstant(5);  // Q = 5 everywhere
  std::vector<TrainingSample> samples(3);
  samples[0].cost = 1;
  samples[1].cost = 3;
  samples[2].cost = 10;
  samples[2].terminal = true;
  const TargetFrame f = NfqTrainer(Config(0.5, true)).FrameOf(model, samples);
  EXPECT_FLOAT_EQ(f.centre, 5 - 2);
  EXPECT_FLOAT_EQ(f.lowest, 1 - 9);
  EXPECT_FLOAT_EQ(f.highest, 10 + 9);
  const TargetFrame plain = NfqTrainer(Config(0.5, false)).FrameOf(model, samples);
  EXPECT_FLOAT_EQ(plain.centre, 0);
  EXPECT_FLOAT_EQ(plain.highest, 10);
}

}  // namespace
}  // namespace plugtherm::learning
