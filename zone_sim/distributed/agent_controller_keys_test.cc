#include "zone_sim/distributed/agent_controller_keys.h"

#include <gtest/gtest.h>

namespace plugtherm::sim::distributed {
namespace {

control::ComfortAssumptions Southern() {
  control::ComfortAssumptions c;
  c.summer_first_month = 11;
  c.summer_last_month = 4;
  return c;
}

// The run's months go to the agents unless the run's own keys set them; the rest is the user's.
TEST(AgentControllerKeys, TheRunsComfortMonthsUnlessTheKeysSetThem) {
  EXPECT_EQ(*AgentControllerKeys("", "c.toml", Southern()), "summer_first_month = 11\nsummer_last_month = 4\n");
  EXPECT_EQ(*AgentControllerKeys("tradeoff = 0.5\n[home_assistant]\nname = \"x\"\n", "c.toml", Southern()),
            "summer_first_month = 11\nsummer_last_month = 4\ntradeoff = 0.5\n[home_assistant]\nname = \"x\"\n");
  EXPECT_EQ(*AgentControllerKeys("summer_first_month = 12\n", "c.toml", Southern()), "summer_last_month = 4\nsummer_first_month = 12\n");
  auto bad = AgentControllerKeys("tradeoff = = 1", "c.toml", Southern());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("c.toml line 1"), std::string::npos) << bad.status().message();
}

}  // namespace
}  // namespace plugtherm::sim::distributed
