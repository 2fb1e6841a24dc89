// The agent in this process, on a wall clock the test moves (AgentEnv), over real DDS on
// domain 210: what depends on wall time is driven by the test, not waited for.
#include "edge_agent/edge_agent.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include "core/dds/dds_node.h"
#include "core/dds/topics.h"

namespace plugtherm::edge {
namespace {

constexpr int kDomain = 210;

// An agent's config on a fresh state dir under `dir` (removed first).
AgentConfig FreshConfig(const std::filesystem::path& dir, const char* zone) {
  std::filesystem::remove_all(dir);
  AgentConfig config;
  config.zone_id = zone;
  config.domain_id = kDomain;
  config.state_dir = (dir / "state").string();
  return config;
}

// An agent that hears no reading for stale_periods periods holds its set-point and says so in
// AgentStatus. Periods are the product's 10 minutes: the hold comes when the test moves the
// clock, which the system clock would take 20 minutes to do.
TEST(EdgeAgentClock, HoldsWhenTheSensorGoesQuietForStalePeriods) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_agent_clock_" + std::to_string(getpid()));
  AgentConfig config = FreshConfig(dir, "quiet");
  config.stale_periods = 2;
  ManualWallClock wall(FromCivil(2026, 1, 5, 9, 0));
  auto agent = EdgeAgent::Create(config, {&wall, nullptr});
  ASSERT_TRUE(agent.ok()) << agent.status().ToString();
  std::atomic<bool> stop{false};
  std::thread run([&] { EXPECT_TRUE((*agent)->Run(stop).ok()); });
  // A failed ASSERT returns early: the agent still stops and joins, so the failure is reported
  // rather than ending in std::terminate.
  struct StopOnExit {
    std::atomic<bool>& stop;
    std::thread& run;
    ~StopOnExit() {
      stop = true;
      if (run.joinable()) run.join();
    }
  } stop_on_exit{stop, run};

  auto node = std::move(dds::Node::Create({kDomain, "sensor", ""})).value();
  auto states = *node->MakeWriter<msg::ZoneState>();
  auto status = *node->MakeReader<msg::AgentStatus>();
  auto setpoints = *node->MakeReader<msg::Setpoint>();
  ASSERT_TRUE(states.WaitForReaders(1, std::chrono::seconds(20)));
  // The agent's answer is volatile: a reader not yet matched when it goes out never sees it.
  const auto matched_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((setpoints.MatchedWriters() < 1 || status.MatchedWriters() < 1) && std::chrono::steady_clock::now() < matched_by)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GE(setpoints.MatchedWriters(), 1) << "the agent's Setpoint writer never matched";
  ASSERT_GE(status.MatchedWriters(), 1) << "the agent's AgentStatus writer never matched";
  msg::ZoneState s;
  s.zone_id("quiet");
  s.step(1);
  s.outdoor_c(9);
  s.solar_w_m2(100);
  s.indoor_rh_pct(45);
  s.indoor_c(21);
  s.mean_radiant_c(NAN);
  // Waits, at most `seconds` of real time (for DDS), for the first sample of `reader` that `want` accepts.
  auto await = [](auto& reader, auto sample, auto want, int seconds = 20) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      reader.Wait(std::chrono::milliseconds(50));
      while (reader.Take(sample))
        if (want(sample)) return true;
    }
    return false;
  };
  // The step was handled (not a status the agent published on starting): then the clock moves.
  // The reading is said again every 2 s: each side of a DDS pairing matches on its own, and an
  // answer sent before the agent's Setpoint writer has matched our reader reaches nobody (it is
  // volatile): the likely way a single answer went missing for 20 s in one full run beside a
  // rebuild (session 12).
  bool answered = false;
  for (int i = 0; i < 10 && !answered; ++i) {
    ASSERT_TRUE(states.Write(s).ok());
    answered = await(setpoints, msg::Setpoint{}, [](const msg::Setpoint& sp) {
      return sp.step() == 1 && sp.source() != static_cast<uint8_t>(control::SetpointSource::kHold);
    }, 2);
  }
  ASSERT_TRUE(answered) << "the reading was answered";
  wall.Advance(2 * config.controller.period_s - 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // several turns of the agent's loop
  msg::Setpoint sp;
  while (setpoints.Take(sp))
    EXPECT_NE(sp.source(), static_cast<uint8_t>(control::SetpointSource::kHold)) << "held before 2 quiet periods";
  wall.Advance(1);
  double held_c = NAN;
  EXPECT_TRUE(await(setpoints, msg::Setpoint{}, [&held_c](const msg::Setpoint& p) {
    held_c = p.setpoint_c();
    return p.source() == static_cast<uint8_t>(control::SetpointSource::kHold);
  })) << "no hold after 2 quiet periods of the agent's clock";
  EXPECT_GE(held_c, config.controller.bounds.min_c);
  EXPECT_LE(held_c, config.controller.bounds.max_c);
  EXPECT_TRUE(await(status, msg::AgentStatus{}, [](const msg::AgentStatus& st) { return st.holding(); }))
      << "the hold is not reported in AgentStatus";
  stop = true;
  run.join();
  agent->reset();
  std::filesystem::remove_all(dir);
}

// exit_with_parent: the agent stops when its parent process changes (the co-simulation's
// simulator died and the child was re-parented).
TEST(EdgeAgentClock, StopsWhenTheParentIsGone) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_agent_parent_" + std::to_string(getpid()));
  AgentConfig config = FreshConfig(dir, "orphan");
  config.exit_with_parent = true;
  std::atomic<int> asked{0};  // the first answer is the parent at start, every later one another
  auto agent = EdgeAgent::Create(config, {nullptr, [&asked] { return asked++ == 0 ? int64_t{100} : int64_t{1}; }});
  ASSERT_TRUE(agent.ok()) << agent.status().ToString();
  std::atomic<bool> stop{false}, returned{false};
  std::thread run([&] {
    EXPECT_TRUE((*agent)->Run(stop).ok());
    returned = true;
  });
  for (int i = 0; i < 400 && !returned; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(returned) << "Run went on after its parent changed";
  stop = true;
  run.join();
  agent->reset();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plugtherm::edge
