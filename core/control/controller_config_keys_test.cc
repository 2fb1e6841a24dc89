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

// Values a controller would run with and produce garbage (or hang) on: refused by name, for
// either variant's preset.
TEST(ControllerConfigKeys, ValuesOutsideTheirRangeAreNamed) {
  for (const char* line : {"nfq_epochs = 1000000000", "metabolic_rate_met = 0.0", "clothing_summer_clo = -1.0",
                           "exploration_floor = 2.0", "exploration_sigma = -0.1", "period_s = 0",
                           "occupied_from_hour = 22\noccupied_until_hour = 8", "initial_setpoint_c = 30.0",
                           "summer_last_month = 13", "prior_exponent = 0.0", "guard_band = 0.9", "hidden_units = [300]",
                           "nfq_epochs = 2.5", "nfq_iterations = 1000000000", "clothing_winter_clo = 10.0",
                           "hidden_units = [4, 4, 4, 4, 4, 4, 4, 4, 4]", "period_s = 1.5",
                           "seed = 1.8446744073709552e19", "seed = -1", "precondition_hours = 13",
                           "precondition_hours = -1", "occupied_from_hour = 6", "occupied_until_hour = 21",
                           "occupancy = \"mon-fri 06-21\"\noccupied_from_hour = 6\noccupied_until_hour = 21",
                           "occupancy = \"weekdays 06-21\"", "occupancy = \"mon 21-06\"", "occupancy = \"mon\"",
                           "occupancy = \"\"", "occupancy = 6"}) {
    for (ControllerVariant v : {ControllerVariant::kNfq, ControllerVariant::kNfqPaper}) {
      auto c = ControllerConfigFor(v, Write(std::string(line) + "\n"));
      ASSERT_FALSE(c.ok()) << line;
      const std::string key = std::string(line).substr(0, std::string(line).find(' '));
      const bool named = c.status().message().find(key) != std::string::npos ||
                         c.status().message().find("occupied_until_hour") != std::string::npos;
      EXPECT_TRUE(named) << line << ": " << c.status().message();
    }
  }
}

// Warm-up hours run up to occupancy, across midnight too.
TEST(ControllerConfigKeys, WarmUpHoursLeadUpToOccupancy) {
  auto c = ControllerConfigFor(ControllerVariant::kNfq,
                               Write("precondition_hours = 3\noccupied_from_hour = 1\noccupied_until_hour = 21\n"));
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  const LocalSeconds monday = FromCivil(2021, 1, 4);
  std::vector<int> warm;
  for (int h = 0; h < 24; ++h)
    if (c->IsWarmUp(monday + h * 3600)) warm.push_back(h);
  EXPECT_EQ(warm, (std::vector<int>{0, 22, 23}));
  c->precondition_hours = 0;
  for (int h = 0; h < 24; ++h) EXPECT_FALSE(c->IsWarmUp(monday + h * 3600)) << h;
}

// The week's text and the every-day pair are one rule: both give the schedule they say.
TEST(ControllerConfigKeys, OccupancyIsAWeek) {
  auto week = ControllerConfigFor(ControllerVariant::kNfq, Write("occupancy = \"mon-fri 07-09 17-23; sat-sun 08-23\"\n"));
  ASSERT_TRUE(week.ok()) << week.status().ToString();
  EXPECT_EQ(week->occupancy.ToString(), "mon-fri 07-09 17-23; sat-sun 08-23");
  auto daily = ControllerConfigFor(ControllerVariant::kNfq, Write("occupied_from_hour = 8\noccupied_until_hour = 18\n"));
  ASSERT_TRUE(daily.ok()) << daily.status().ToString();
  EXPECT_EQ(daily->occupancy.ToString(), "daily 08-18");
  EXPECT_EQ(PresetConfig(ControllerVariant::kNfqPaper).occupancy.ToString(), "daily 06-21");
}

// The file's `controller` key picks the preset; asking for another variant is an error.
TEST(ControllerConfigKeys, TheControllerKeyPicksThePreset) {
  auto paper = ControllerConfigFor(ControllerVariant::kNfqPaper, Write("controller = \"nfq-paper\"\n"));
  ASSERT_TRUE(paper.ok());
  EXPECT_EQ(paper->nfq.gamma, 0.98);
  auto mismatch = ControllerConfigFor(ControllerVariant::kNfq, Write("controller = \"nfq-paper\"\n"));
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.status().message().find("controller"), std::string::npos);
  auto nfq = ControllerConfigFor(ControllerVariant::kNfq, "");
  ASSERT_TRUE(nfq.ok());
  EXPECT_TRUE(nfq->comfort_guard);
  EXPECT_FALSE(ControllerConfigFor(ControllerVariant::kNfq, Write("controller = \"nfq9\"\n")).ok());
}

// The derived controllers keep their switches whichever way the file is read: on their own
// preset (the edge agent and the trainer) or on nfq's (the simulator's ControllerConfigFor).
TEST(ControllerConfigKeys, DerivedControllersKeepTheirSwitches) {
  const std::string file = Write("prior_days = 7\nanticipate = true\nnetwork_decides = false\ngamma = 0.8\n");
  for (ControllerVariant v : {ControllerVariant::kPmvRule, ControllerVariant::kNfqNetwork}) {
    ControllerConfig agent = PresetConfig(v);
    ASSERT_TRUE(LoadControllerConfig(file, agent).ok());
    auto sim = ControllerConfigFor(v, file);
    ASSERT_TRUE(sim.ok()) << sim.status().ToString();
    EXPECT_EQ(agent.variant, v);
    EXPECT_EQ(sim->variant, v);
    EXPECT_EQ(agent.prior_days, sim->prior_days);
    EXPECT_EQ(agent.anticipate, sim->anticipate);
    EXPECT_EQ(agent.network_decides, sim->network_decides);
    EXPECT_DOUBLE_EQ(agent.nfq.gamma, 0.8);
    EXPECT_DOUBLE_EQ(sim->nfq.gamma, 0.8);
  }
  ControllerConfig rule = PresetConfig(ControllerVariant::kPmvRule);
  ASSERT_TRUE(LoadControllerConfig(file, rule).ok());
  EXPECT_EQ(rule.prior_days, kRuleAloneDays);
  ControllerConfig network = PresetConfig(ControllerVariant::kNfqNetwork);
  ASSERT_TRUE(LoadControllerConfig(file, network).ok());
  EXPECT_TRUE(network.network_decides);
  EXPECT_FALSE(network.anticipate);
}

TEST(ControllerConfigKeys, SyntaxErrorNamesTheLine) {
  ControllerConfig c;
  auto s = LoadControllerConfig(Write("gamma = 0.9\nweight_decay = = 1\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("line 2"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace plugtherm::control
