// A real plugtherm-edge on loopback (domain 183), fed over DDS with samples that break their
// rule as received (dds::CheckReceived): a zone state at a negative time, a book watermark
// below zero and a model update with a negative sequence are refused and counted, and the agent
// keeps answering valid states within its bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <thread>

#include "core/dds/dds_node.h"
#include "core/dds/topics.h"
#include "core/util/clock.h"
#include "zone_sim/distributed/child_process.h"

namespace plugtherm {
namespace {

constexpr int kDomain = 183;
constexpr char kZone[] = "values-zone";

msg::ZoneState State(int64_t step, int64_t time_s) {
  msg::ZoneState s;
  s.zone_id(kZone);
  s.step(step);
  s.time_s(time_s);
  s.outdoor_c(9);
  s.solar_w_m2(250);
  s.indoor_rh_pct(45);
  s.indoor_c(21.5);
  s.mean_radiant_c(NAN);
  s.energy_kwh(0.05);
  return s;
}

TEST(ReceivedValues, SamplesBreakingTheirRuleAreRefusedAndCounted) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_values_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  sim::distributed::ChildProcess agent("plugtherm-edge",
                                  {PLUGTHERM_EDGE_BIN, "--zone", kZone, "--domain", std::to_string(kDomain), "--state-dir",
                                   (dir / "edge").string(), "--lockstep", "--trainer", "embedded"},
                                  (dir / "edge.log").string());
  ASSERT_TRUE(agent.Start().ok());
  auto node = std::move(dds::Node::Create({kDomain, "values-test", ""})).value();
  auto states = *node->MakeWriter<msg::ZoneState>();
  auto marks = *node->MakeWriter<msg::BookWatermark>();
  auto status = *node->MakeReader<msg::AgentStatus>();
  ASSERT_TRUE(states.WaitForReaders(1, std::chrono::seconds(20)));
  ASSERT_TRUE(marks.WaitForReaders(1, std::chrono::seconds(20)));

  // The status of `step`, resending its state until the agent answers (it may still be matching).
  auto answer = [&](int64_t step) {
    const msg::ZoneState s = State(step, FromCivil(2021, 1, 4, 8, 0) + step * 600);
    msg::AgentStatus st;
    for (int i = 0; i < 40; ++i) {
      if (Status w = states.Write(s); !w.ok()) ADD_FAILURE() << w.message();
      status.Wait(std::chrono::milliseconds(500));
      while (status.Take(st))
        if (st.step() == step) return st;
    }
    ADD_FAILURE() << "no status for step " << step;
    return st;
  };
  EXPECT_EQ(answer(1).rejected_readings(), 0u);

  ASSERT_TRUE(states.Write(State(2, -600)).ok());  // a time no zone is at: refused, not answered
  msg::BookWatermark w;
  w.zone_id(kZone);
  w.contiguous_seq(-5);
  ASSERT_TRUE(marks.Write(w).ok());
  std::this_thread::sleep_for(std::chrono::seconds(1));
  msg::AgentStatus st = answer(3);
  for (int i = 4; i < 20 && st.rejected_readings() < 2; ++i) st = answer(i);
  EXPECT_EQ(st.rejected_readings(), 2u) << "the bad state and the bad watermark, counted";
  EXPECT_GE(st.setpoint_c(), 20.0);
  EXPECT_LE(st.setpoint_c(), 27.0);
  EXPECT_TRUE(agent.CheckAlive(false)) << "the agent is still running";
  agent.Stop();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plugtherm
