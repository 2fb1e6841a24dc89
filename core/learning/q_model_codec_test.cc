#include "core/learning/q_model_codec.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <zlib.h>

namespace plugtherm::learning {
namespace {

QModel TrainedLookingModel() {
  QModel m;
  Random rng(9);
  m.mlp().InitializeRandom(rng);
  Eigen::VectorXf mean(4), scale(4);
  mean << 10, 200, 45, 21;
  scale << 0.2f, 0.005f, 0.1f, 0.5f;
  m.SetInputScaling(mean, scale);
  return m;
}

void Reseal(std::vector<uint8_t>& bytes) {
  const uint32_t crc = static_cast<uint32_t>(crc32(0L, bytes.data(), static_cast<uInt>(bytes.size() - 4)));
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
}

TEST(QModelCodec, RoundTripIsExact) {
  const QModel m = TrainedLookingModel();
  auto decoded = DecodeQModel(EncodeQModel(m), MlpShape{});
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->mlp().parameters(), m.mlp().parameters());
  EXPECT_EQ(decoded->input_mean(), m.input_mean());
  const StateVector s{5, 300, 40, 20};
  EXPECT_EQ(decoded->Evaluate(s), m.Evaluate(s));
}

TEST(QModelCodec, ActionInputModelRoundTripsAndIsRefusedWhereOutputsPerActionAreExpected) {
  QModel m(QNetworkShape(ActionEncoding::kActionInput, {6, 6}));
  Random rng(10);
  m.mlp().InitializeRandom(rng);
  const auto bytes = EncodeQModel(m);
  auto decoded = DecodeQModel(bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded->encoding(), ActionEncoding::kActionInput);
  const StateVector s{5, 300, 40, 20};
  EXPECT_EQ(decoded->Evaluate(s), m.Evaluate(s));
  EXPECT_FALSE(DecodeQModel(bytes, MlpShape{}).ok());
}

TEST(QModelCodec, FlippedByteFailsChecksum) {
  auto bytes = EncodeQModel(TrainedLookingModel());
  bytes[bytes.size() / 2] ^= 0x40;
  auto r = DecodeQModel(bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("checksum"), std::string::npos);
}

TEST(QModelCodec, TruncatedIsRejected) {
  auto bytes = EncodeQModel(TrainedLookingModel());
  bytes.resize(bytes.size() - 9);
  EXPECT_FALSE(DecodeQModel(bytes).ok());
  EXPECT_FALSE(DecodeQModel({}).ok());
}

TEST(QModelCodec, NaNWeightIsRejectedEvenWithValidChecksum) {
  auto bytes = EncodeQModel(TrainedLookingModel());
  const float nan = NAN;
  std::memcpy(bytes.data() + bytes.size() - 8, &nan, 4);  // last parameter
  Reseal(bytes);
  auto r = DecodeQModel(bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("non-finite"), std::string::npos);
}

TEST(QModelCodec, UnexpectedShapeIsRejected) {
  QModel other(MlpShape{4, {20, 20}, 3});
  auto r = DecodeQModel(EncodeQModel(other), MlpShape{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("shape"), std::string::npos);
}

TEST(QModelCodec, WrongVersionIsRejected) {
  auto bytes = EncodeQModel(TrainedLookingModel());
  const uint32_t v = 99;
  std::memcpy(bytes.data() + 4, &v, 4);
  Reseal(bytes);
  auto r = DecodeQModel(bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("version"), std::string::npos);
}

}  // namespace
}  // namespace plugtherm::learning
