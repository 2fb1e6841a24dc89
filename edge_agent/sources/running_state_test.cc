#include "edge_agent/sources/running_state.h"

#include <gtest/gtest.h>

namespace plugtherm::edge {
namespace {

TEST(RunningState, ReadsWhatDevicesReport) {
  EXPECT_TRUE(*ParseRunning(R"({"running_state": "heat", "local_temperature": 19})", "running_state"));
  EXPECT_FALSE(*ParseRunning(R"({"running_state": "idle"})", "running_state"));
  EXPECT_TRUE(*ParseRunning("ON", ""));
  EXPECT_FALSE(*ParseRunning(R"({"state": {"on": false}})", "state.on"));
  EXPECT_TRUE(*ParseRunning(R"({"power": 812.5})", "power"));
  EXPECT_FALSE(*ParseRunning(R"({"power": 0})", "power"));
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

}  // namespace
}  // namespace plugtherm::edge
