#include "edge_agent/sources/running_state.h"

#include <gtest/gtest.h>

namespace plugtherm::edge {
namespace {

TEST(RunningState, ReadsWhatDevicesReport) {
  EXPECT_TRUE(ParseRunning(R"({"running_state": "heat", "local_temperature": 19})", "running_state")->running);
  EXPECT_FALSE(ParseRunning(R"({"running_state": "idle"})", "running_state")->running);
  EXPECT_TRUE(ParseRunning("ON", "")->running);
  EXPECT_FALSE(ParseRunning(R"({"state": {"on": false}})", "state.on")->running);
  EXPECT_TRUE(ParseRunning(R"({"power": 812.5})", "power")->running);
  EXPECT_FALSE(ParseRunning(R"({"power": 0})", "power")->running);
  // Which way, when it says.
  EXPECT_EQ(ParseRunning(R"({"hvac_action": "cooling"})", "hvac_action")->cooling, std::optional<bool>(true));
  EXPECT_EQ(ParseRunning("Heat", "")->cooling, std::optional<bool>(false));
  EXPECT_EQ(ParseRunning("on", "")->cooling, std::nullopt);
  Status s = ParseRunning(R"({"running_state": "defrosting?"})", "running_state").status();
  EXPECT_NE(s.message().find("'defrosting?' is not one of"), std::string::npos) << s.message();
  EXPECT_FALSE(ParseRunning(R"({"x": 1})", "running_state").ok());
}

// Time running is weighted between reports, whenever they come.
TEST(RunningState, CountsTheTimeItRan) {
  RunningState r;
  EXPECT_FALSE(r.known());
  EXPECT_EQ(r.TakeRunningSeconds(0), 0);
  ASSERT_TRUE(r.Offer("heat", "", 100).ok());
  ASSERT_TRUE(r.Offer("idle", "", 400).ok());  // ran 300 s
  ASSERT_TRUE(r.Offer("heat", "", 500).ok());
  EXPECT_DOUBLE_EQ(r.TakeRunningSeconds(600), 400);  // 300 + 100
  EXPECT_DOUBLE_EQ(r.TakeRunningSeconds(1200), 600);  // still running
  ASSERT_TRUE(r.Offer("off", "", 1500).ok());
  EXPECT_DOUBLE_EQ(r.TakeRunningSeconds(1800), 300);
  EXPECT_TRUE(r.known());
  EXPECT_FALSE(r.running());
}

// Which way the device ran in each step: a heat pump that heats, then cools on a sunny noon,
// then idles; a plain "on" says running but not which way.
TEST(RunningState, TellsWhichWayItRanInEachStep) {
  RunningState r;
  EXPECT_EQ(r.TakeDirection(), std::nullopt);
  ASSERT_TRUE(r.Offer("heat", "", 100).ok());
  EXPECT_EQ(r.TakeDirection(), std::optional<bool>(false));
  EXPECT_EQ(r.TakeDirection(), std::optional<bool>(false));  // still heating, no new report
  ASSERT_TRUE(r.Offer("cool", "", 700).ok());
  ASSERT_TRUE(r.Offer("idle", "", 800).ok());
  EXPECT_EQ(r.TakeDirection(), std::optional<bool>(true));  // it cooled in this step
  EXPECT_EQ(r.TakeDirection(), std::nullopt);               // idle since
  ASSERT_TRUE(r.Offer("on", "", 1500).ok());
  EXPECT_EQ(r.TakeDirection(), std::nullopt);
}

// A report older than what was already counted (late through the broker) counts from then, so
// time running never goes negative and is never counted twice.
TEST(RunningState, ALateReportDoesNotRunTimeBackwards) {
  RunningState r;
  ASSERT_TRUE(r.Offer("heat", "", 100).ok());
  EXPECT_DOUBLE_EQ(r.TakeRunningSeconds(700), 600);
  ASSERT_TRUE(r.Offer("idle", "", 400).ok());  // made before the Take at 700, arrived after it
  EXPECT_DOUBLE_EQ(r.TakeRunningSeconds(1300), 0);
  ASSERT_TRUE(r.Offer("heat", "", 1300.25).ok());
  ASSERT_TRUE(r.Offer("idle", "", 1312.75).ok());
  EXPECT_DOUBLE_EQ(r.TakeRunningSeconds(1900), 12.5);  // stamped reports keep their fractions
}

TEST(RunningState, AReportsOwnTimeIsEpochMilliseconds) {
  EXPECT_DOUBLE_EQ(*ReportTimeSeconds(R"({"running_state": "heat", "last_seen": 1766361600250})", "last_seen"), 1766361600.25);
  for (const char* bad : {R"({"last_seen": "2026-12-22T01:00:00Z"})", R"({"last_seen": -1})", R"({"running_state": "heat"})"}) {
    Status s = ReportTimeSeconds(bad, "last_seen").status();
    EXPECT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.message().find("last_seen"), std::string::npos) << s.message();
  }
}

}  // namespace
}  // namespace plugtherm::edge
