#include "core/dds/conversions.h"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/learning/q_model_codec.h"

namespace plugtherm::dds {
namespace {

control::Transition ATransition() {
  control::Transition t;
  t.zone_id = "zone0";
  t.seq = 7;
  t.step_time = 40000000;
  t.state = {5, 100, 40, 21};
  t.next_state = {5, 110, 41, 21.2f};
  t.action = control::Action::kIncrease;
  t.energy_kwh = 0.2;
  t.pmv = -0.3;
  t.next_pmv = -0.2;
  t.setpoint_c = 22;
  t.source = control::SetpointSource::kModel;
  return t;
}

void ExpectRefused(const Status& s, const char* named) {
  ASSERT_FALSE(s.ok()) << named;
  EXPECT_NE(s.message().find(named), std::string::npos) << s.message();
}

TEST(Conversions, TransitionsRoundTripAndBadOnesAreRefusedByName) {
  auto back = FromMessage(ToMessage(ATransition()));
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->seq, 7);
  EXPECT_EQ(back->setpoint_c, 22);
  EXPECT_EQ(back->source, control::SetpointSource::kModel);
  msg::Transition m = ToMessage(ATransition());
  m.source(static_cast<uint8_t>(control::kLastSetpointSource) + 1);
  ExpectRefused(FromMessage(m).status(), "source");
  m = ToMessage(ATransition());
  m.manual(true);  // a manual transition says so in its source too
  ExpectRefused(FromMessage(m).status(), "source 11 with manual 1");
  m = ToMessage(ATransition());
  m.source(static_cast<uint8_t>(control::SetpointSource::kHold));
  ExpectRefused(FromMessage(m).status(), "source 3");
  m = ToMessage(ATransition());
  m.pmv(std::nan(""));
  ExpectRefused(FromMessage(m).status(), "pmv = nan");
  m = ToMessage(ATransition());
  m.state()[3] = INFINITY;
  ExpectRefused(FromMessage(m).status(), "state = inf");
  m = ToMessage(ATransition());
  m.zone_id(std::string(300, 'z'));
  ExpectRefused(FromMessage(m).status(), "zone_id of 300 characters");
  m = ToMessage(ATransition());
  m.setpoint_c(80);
  ExpectRefused(FromMessage(m).status(), "setpoint_c = 80");
}

TEST(Conversions, SetpointsAndModelUpdatesCarryWhatTheyAreBuiltFrom) {
  control::Decision d;
  d.setpoint_c = 23.5;
  d.hvac_on = true;
  d.source = control::SetpointSource::kExploration;
  const msg::Setpoint sp = ToSetpoint("zone0", 41, d);
  EXPECT_EQ(sp.zone_id(), "zone0");
  EXPECT_EQ(sp.step(), 41);
  EXPECT_EQ(sp.setpoint_c(), 23.5);
  EXPECT_TRUE(sp.hvac_on());
  EXPECT_EQ(sp.source(), static_cast<uint8_t>(control::SetpointSource::kExploration));
  EXPECT_TRUE(CheckReceived(sp).ok());

  const msg::ModelUpdate u = ToMessage(storage::StoredModel{"zone0", 4, 300, {1, 2, 3}}, 9);
  EXPECT_EQ(u.zone_id(), "zone0");
  EXPECT_EQ(u.version(), 4u);
  EXPECT_EQ(u.request_id(), 9u);
  EXPECT_EQ(u.trained_up_to_seq(), 300);
  EXPECT_EQ(u.model(), (std::vector<uint8_t>{1, 2, 3}));
}

TEST(Conversions, TrainRequestsRoundTripWithTheirBaseModel) {
  const auto network = control::PresetConfig(control::ControllerVariant::kNfq).network;
  control::RetrainRequest r;
  r.zone_id = "zone0";
  r.request_id = 3;
  r.up_to_seq = 144;
  r.tradeoff = 0.25;
  r.init_seed = 77;
  r.base_version = 2;
  r.base_model = learning::QModel(network);
  msg::TrainRequest m = ToMessage(r, 0xabcdu);
  EXPECT_EQ(m.config_digest(), 0xabcdu);
  auto back = FromMessage(m, network);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->zone_id, "zone0");
  EXPECT_EQ(back->request_id, 3u);
  EXPECT_EQ(back->up_to_seq, 144);
  EXPECT_EQ(back->tradeoff, 0.25);
  EXPECT_EQ(back->init_seed, 77u);
  EXPECT_EQ(back->base_version, 2u);
  EXPECT_EQ(learning::EncodeQModel(back->base_model), m.base_model());
  m.base_model().back() ^= 1;  // the checksum no longer holds
  EXPECT_FALSE(FromMessage(m, network).ok());
}

TEST(Conversions, ReceivedMessagesMeetTheirRules) {
  msg::ZoneState z;
  z.zone_id("zone0");
  z.step(3);
  z.time_s(40000000);
  EXPECT_TRUE(CheckReceived(z).ok());
  z.indoor_c(std::nan(""));  // a reading: the decision cycle holds and counts it
  EXPECT_TRUE(CheckReceived(z).ok());
  z.time_s(-5);
  ExpectRefused(CheckReceived(z), "time_s = -5");

  msg::Setpoint sp;
  sp.zone_id("zone0");
  sp.setpoint_c(22);
  EXPECT_TRUE(CheckReceived(sp).ok());
  sp.setpoint_c(200);
  ExpectRefused(CheckReceived(sp), "setpoint_c = 200");
  sp.setpoint_c(std::nan(""));
  ExpectRefused(CheckReceived(sp), "setpoint_c = nan");
  sp.setpoint_c(22);
  sp.source(static_cast<uint8_t>(control::kLastSetpointSource) + 1);
  ExpectRefused(CheckReceived(sp), fmt::format("source = {}", static_cast<int>(control::kLastSetpointSource) + 1).c_str());

  msg::TrainRequest r;
  r.zone_id("zone0");
  r.up_to_seq(12);
  r.tradeoff(0.5);
  EXPECT_TRUE(CheckReceived(r).ok());
  r.tradeoff(std::nan(""));
  ExpectRefused(CheckReceived(r), "tradeoff = nan");
  r.tradeoff(0.5);
  r.up_to_seq(0);
  ExpectRefused(CheckReceived(r), "up_to_seq = 0");
  r.up_to_seq(12);
  r.zone_id("a'b");
  ExpectRefused(CheckReceived(r), "zone_id 'a'b'");

  msg::BookWatermark w;
  w.zone_id("zone0");
  w.contiguous_seq(-1);
  ExpectRefused(CheckReceived(w), "contiguous_seq = -1");
  msg::ModelUpdate u;
  u.zone_id("zone0");
  u.trained_up_to_seq(-3);
  ExpectRefused(CheckReceived(u), "trained_up_to_seq = -3");
}

}  // namespace
}  // namespace plugtherm::dds
