#include "core/control/learning_digest.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <vector>

namespace plugtherm::control {
namespace {

TEST(LearningConfigDigest, EqualConfigurationsGiveEqualDigests) {
  ControllerConfig a, b;
  EXPECT_EQ(LearningConfigDigest(a), LearningConfigDigest(b));
  EXPECT_EQ(LearningConfigDigest(a), LearningConfigDigest(a));
}

// Each of these changes what a retrain returns, so the trainer must tell them apart.
TEST(LearningConfigDigest, EveryLearningFieldChangesIt) {
  const std::vector<std::pair<const char*, std::function<void(ControllerConfig&)>>> changes = {
      {"hidden", [](ControllerConfig& c) { c.network.hidden = {6, 6}; }},
      {"depth", [](ControllerConfig& c) { c.network.hidden = {10}; }},
      {"action input", [](ControllerConfig& c) { c.network = learning::MlpShape{5, {10, 10}, 1}; }},
      {"gamma", [](ControllerConfig& c) { c.nfq.gamma = 0.9; }},
      {"gamma, last bit", [](ControllerConfig& c) { c.nfq.gamma = std::nextafter(c.nfq.gamma, 1.0); }},
      {"iterations", [](ControllerConfig& c) { c.nfq.iterations += 1; }},
      {"epochs", [](ControllerConfig& c) { c.nfq.epochs += 1; }},
      {"terminal_q", [](ControllerConfig& c) { c.nfq.terminal_q = 2; }},
      {"terminal_is_cost_held", [](ControllerConfig& c) { c.nfq.terminal_is_cost_held = !c.nfq.terminal_is_cost_held; }},
      {"warm_start", [](ControllerConfig& c) { c.nfq.warm_start = !c.nfq.warm_start; }},
      {"weight_decay", [](ControllerConfig& c) { c.nfq.weight_decay = 0; }},
      {"center_targets", [](ControllerConfig& c) { c.nfq.center_targets = !c.nfq.center_targets; }},
      {"eta_plus", [](ControllerConfig& c) { c.nfq.rprop.eta_plus = 1.3f; }},
      {"eta_minus", [](ControllerConfig& c) { c.nfq.rprop.eta_minus = 0.4f; }},
      {"initial_step", [](ControllerConfig& c) { c.nfq.rprop.initial_step = 0.2f; }},
      {"min_step", [](ControllerConfig& c) { c.nfq.rprop.min_step = 1e-7f; }},
      {"max_step", [](ControllerConfig& c) { c.nfq.rprop.max_step = 10.0f; }},
      {"period_s", [](ControllerConfig& c) { c.period_s = 300; }},
      {"training_window_days", [](ControllerConfig& c) { c.training_window_days = 28; }},
      {"setpoint feature", [](ControllerConfig& c) { c.features.setpoint = !c.features.setpoint; }},
      {"hour feature", [](ControllerConfig& c) { c.features.hour_of_day = !c.features.hour_of_day; }},
      {"terminals_end_episodes", [](ControllerConfig& c) { c.terminals_end_episodes = !c.terminals_end_episodes; }},
      {"comfort_penalty", [](ControllerConfig& c) { c.comfort_penalty = 0.5; }},
      {"comfort_limit", [](ControllerConfig& c) { c.comfort_limit = 0.7; }},
      {"mask_bound_actions", [](ControllerConfig& c) { c.mask_bound_actions = !c.mask_bound_actions; }},
      {"bounds", [](ControllerConfig& c) { c.bounds.max_c = 26; }},
  };
  const uint64_t base = LearningConfigDigest(ControllerConfig{});
  std::set<uint64_t> seen{base};
  for (const auto& [name, change] : changes) {
    ControllerConfig c;
    change(c);
    EXPECT_TRUE(seen.insert(LearningConfigDigest(c)).second) << name << " left the digest equal to another's";
  }
}

// What each request carries, or what only the agent uses, must not split agents from a trainer.
TEST(LearningConfigDigest, AgentOnlySettingsLeaveItAlone) {
  const uint64_t base = LearningConfigDigest(ControllerConfig{});
  ControllerConfig c;
  c.tradeoff = 0.9;
  c.seed = 77;
  c.occupancy = WeekSchedule::EveryDay(7, 19);
  c.min_transitions_to_train = 40;
  c.exploration.floor = 0.2;
  EXPECT_EQ(LearningConfigDigest(c), base);
}

}  // namespace
}  // namespace plugtherm::control
