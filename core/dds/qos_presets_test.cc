// The QoS each preset gives Fast DDS: the link's heartbeat and lease, and the command deadline
// on Setpoint's preset only.
#include "core/dds/fastdds_qos.h"

#include <gtest/gtest.h>

namespace plugtherm::dds {
namespace {

int64_t Ms(const eprosima::fastrtps::Duration_t& d) { return static_cast<int64_t>(d.seconds) * 1000 + d.nanosec / 1000000; }

TEST(QosPresets, EachLinkGivesItsHeartbeatAndLease) {
  for (const LinkTiming& t : kLinkTimings) {
    auto q = WriterQos(QosPreset::kLatched, t);
    EXPECT_EQ(Ms(q.reliable_writer_qos().times.heartbeatPeriod), t.heartbeat_ms) << t.name;
    EXPECT_EQ(Ms(q.liveliness().lease_duration), t.liveliness_lease_ms) << t.name;
    // A watch reader asks for no shorter a lease than any link offers, so it hears them all.
    EXPECT_GE(Ms(ReaderQos(QosPreset::kLatched, true).liveliness().lease_duration), t.liveliness_lease_ms) << t.name;
  }
  EXPECT_EQ(kWifiTiming.heartbeat_ms, 500);
  EXPECT_EQ(kWifiTiming.participant_lease_ms, 30000);
  EXPECT_EQ(LinkTimingNamed("wifi", "link")->heartbeat_ms, 500);
  EXPECT_EQ(LinkTimingNamed("wlan", "--link").status().message(), "--link 'wlan' is not a link (one of: loopback, lan, wifi)");
}

TEST(QosPresets, OnlySetpointsHaveADeadline) {
  EXPECT_EQ(Ms(WriterQos(QosPreset::kCommand, kLanTiming, 4000).deadline().period), 4000);
  EXPECT_EQ(Ms(ReaderQos(QosPreset::kCommand, true, 4000).deadline().period), 4000);
  EXPECT_EQ(WriterQos(QosPreset::kCommand, kLanTiming, 0).deadline().period, eprosima::fastrtps::c_TimeInfinite);
  EXPECT_EQ(WriterQos(QosPreset::kLatched, kLanTiming, 4000).deadline().period, eprosima::fastrtps::c_TimeInfinite);
  EXPECT_EQ(ReaderQos(QosPreset::kLatestState, false, 4000).deadline().period, eprosima::fastrtps::c_TimeInfinite);
}

}  // namespace
}  // namespace plugtherm::dds
