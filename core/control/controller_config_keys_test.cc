#include "core/control/controller_config_keys.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace plugtherm::control {
namespace {

std::string Write(const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("plugtherm_ctl_cfg_" + std::to_string(getpid()) + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(ControllerConfigKeys, ReadsLearningKeys) {
  ControllerConfig c;
  ASSERT_TRUE(LoadControllerConfig(Write("gamma = 0.9\nweight_decay = 0.01\ncenter_targets = false\n"
                                         "terminal_is_cost_held = false\nhidden_units = [6]\n"), c).ok());
  EXPECT_DOUBLE_EQ(c.nfq.gamma, 0.9);
  EXPECT_DOUBLE_EQ(c.nfq.weight_decay, 0.01);
  EXPECT_FALSE(c.nfq.center_targets);
  EXPECT_FALSE(c.nfq.terminal_is_cost_held);
  EXPECT_EQ(c.network, (learning::MlpShape{4, {6}, 3}));
}

TEST(ControllerConfigKeys, AgentKeysAreUnknownHere) {
  ControllerConfig c;
  auto s = LoadControllerConfig(Write("zone_id = \"a\"\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("unknown key 'zone_id'"), std::string::npos) << s.message();
}

TEST(ControllerConfigKeys, ValuesNoControllerCanRunWithAreNamed) {
  ControllerConfig c;
  auto s = LoadControllerConfig(Write("weight_decay = -1.0\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("weight_decay -1 outside"), std::string::npos) << s.message();
  c = {};
  s = LoadControllerConfig(Write("gamma = 1.0\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("gamma"), std::string::npos) << s.message();
}

TEST(ControllerConfigKeys, SyntaxErrorNamesTheLine) {
  ControllerConfig c;
  auto s = LoadControllerConfig(Write("gamma = 0.9\nweight_decay = = 1\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("line 2"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace plugtherm::control
