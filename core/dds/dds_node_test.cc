// Two nodes on loopback (DDS domain 209): samples reach the reader of their topic, a zone reader
// gets its own zone only, a watch reader tells a zone whose Setpoints stopped, and a bad domain,
// zone or deadline is refused before anything is created.
#include "core/dds/dds_node.h"

#include <algorithm>
#include <memory>
#include <gtest/gtest.h>
#include <thread>

namespace plugtherm::dds {
namespace {

constexpr int kDomain = 209;

msg::Setpoint ASetpoint(const std::string& zone, int64_t step) {
  msg::Setpoint sp;
  sp.zone_id(zone);
  sp.step(step);
  sp.setpoint_c(21);
  return sp;
}

TEST(Node, WritersReachReadersAndZoneReadersOnlyTheirZone) {
  auto a = Node::Create({kDomain, "node-test-writer", ""});
  auto b = Node::Create({kDomain, "node-test-reader", ""});
  ASSERT_TRUE(a.ok() && b.ok()) << a.status().ToString() << b.status().ToString();
  auto writer = (*a)->MakeWriter<msg::Setpoint>();
  auto all = (*b)->MakeReader<msg::Setpoint>();
  auto mine = (*b)->MakeZoneReader<msg::Setpoint>("zoneA");
  ASSERT_TRUE(writer.ok() && all.ok() && mine.ok());
  ASSERT_TRUE(writer->WaitForReaders(2, std::chrono::seconds(20)));
  ASSERT_TRUE(writer->Write(ASetpoint("zoneB", 1)).ok());
  ASSERT_TRUE(writer->Write(ASetpoint("zoneA", 2)).ok());
  std::vector<std::string> heard_all, heard_mine;
  msg::Setpoint sp;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((heard_all.size() < 2 || heard_mine.empty()) && std::chrono::steady_clock::now() < deadline) {
    all->Wait(std::chrono::milliseconds(50));
    while (all->Take(sp)) heard_all.push_back(sp.zone_id());
    while (mine->Take(sp)) heard_mine.push_back(sp.zone_id());
  }
  mine->Wait(std::chrono::milliseconds(200));  // zoneB, were it let through, would be here by now
  while (mine->Take(sp)) heard_mine.push_back(sp.zone_id());
  std::sort(heard_all.begin(), heard_all.end());  // taken by instance, not in write order
  EXPECT_EQ(heard_all, (std::vector<std::string>{"zoneA", "zoneB"}));
  EXPECT_EQ(heard_mine, (std::vector<std::string>{"zoneA"}));
  EXPECT_EQ(all->MatchedWriters(), 1);
}

NodeOptions WithDeadline(const std::string& name, int deadline_ms) {
  NodeOptions o;
  o.domain_id = kDomain;
  o.name = name;
  o.command_deadline_ms = deadline_ms;
  return o;
}

// Waits up to `seconds` for `done`, taking every sample meanwhile.
template <typename F>
bool TakeUntil(Reader<msg::Setpoint> reader, F done, double seconds) {  // a handle: copies share the reader
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  msg::Setpoint sp;
  while (std::chrono::steady_clock::now() < deadline) {
    while (reader.Take(sp)) {}
    if (done()) return true;
    reader.Wait(std::chrono::milliseconds(20));
  }
  return false;
}

TEST(Node, AWatchReaderTellsAZoneWhoseSetpointsStopped) {
  constexpr int kDeadlineMs = 400;
  auto agent = Node::Create(WithDeadline("node-test-agent", kDeadlineMs));
  auto device = Node::Create(WithDeadline("node-test-device", kDeadlineMs));
  // Asks for a Setpoint every 200 ms: more than the agent promises, so DDS pairs them not.
  auto eager = Node::Create(WithDeadline("node-test-eager", kDeadlineMs / 2));
  ASSERT_TRUE(agent.ok() && device.ok() && eager.ok());
  auto writer = (*agent)->MakeWriter<msg::Setpoint>();
  auto watch = (*device)->MakeWatchReader<msg::Setpoint>();
  auto plain = (*device)->MakeReader<msg::Setpoint>();
  auto unmatched = (*eager)->MakeWatchReader<msg::Setpoint>();
  ASSERT_TRUE(writer.ok() && watch.ok() && plain.ok() && unmatched.ok());
  ASSERT_TRUE(writer->WaitForReaders(2, std::chrono::seconds(20)));

  // Deciding every 100 ms: never late.
  int64_t step = 0;
  bool ever_late = false;
  msg::Setpoint sp;
  bool heard = false;
  for (int i = 0; i < 15; ++i) {
    ASSERT_TRUE(writer->Write(ASetpoint("zoneA", ++step)).ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (heard) ever_late = ever_late || watch->Late("zoneA");  // before Take, which clears it
    while (watch->Take(sp)) heard = true;
    while (plain->Take(sp)) {}
  }
  ASSERT_TRUE(heard);
  EXPECT_FALSE(ever_late);
  // Stopped: late within the deadline (and some scheduling), and only to the watch reader.
  EXPECT_TRUE(TakeUntil(*watch, [&] { return watch->Late("zoneA"); }, 5.0));
  EXPECT_FALSE(watch->Late("zoneB"));
  EXPECT_FALSE(plain->Late("zoneA"));
  // Deciding again: on time from the next sample on.
  ASSERT_TRUE(writer->Write(ASetpoint("zoneA", ++step)).ok());
  EXPECT_TRUE(TakeUntil(*watch, [&] { return !watch->Late("zoneA"); }, 5.0));
  EXPECT_EQ(writer->MatchedReaders(), 2);
  EXPECT_EQ(unmatched->MatchedWriters(), 0);
}

// A Pi on Wi-Fi offers a longer liveliness lease than the LAN; a watch reader still hears it.
TEST(Node, AWatchReaderHearsEveryLink) {
  NodeOptions wifi = WithDeadline("node-test-wifi", 0);
  wifi.link = "wifi";
  auto pi = Node::Create(wifi);
  auto dash = Node::Create(WithDeadline("node-test-dash", 0));
  ASSERT_TRUE(pi.ok() && dash.ok()) << pi.status().ToString();
  auto writer = (*pi)->MakeWriter<msg::AgentStatus>();
  auto watch = (*dash)->MakeWatchReader<msg::AgentStatus>();
  ASSERT_TRUE(writer.ok() && watch.ok());
  EXPECT_TRUE(writer->WaitForReaders(1, std::chrono::seconds(20)));
  NodeOptions bad = WithDeadline("node-test", 0);
  bad.link = "wlan";
  EXPECT_EQ(Node::Create(bad).status().message(), "dds: link 'wlan' is not a link (one of: loopback, lan, wifi)");
}

// How trainers find each other: by the names of the participants discovery reports alive.
TEST(Node, PeersAreNamedUntilTheyLeave) {
  auto a = Node::Create({kDomain, "node-test-peer/a", ""});
  auto b = std::make_unique<Result<std::unique_ptr<Node>>>(Node::Create({kDomain, "node-test-peer/b", ""}));
  auto other = Node::Create({kDomain, "node-test-other", ""});
  ASSERT_TRUE(a.ok() && b->ok() && other.ok());
  auto peers = [&] { return (*a)->PeerNames("node-test-peer/"); };
  const std::vector<std::string> just_b{"node-test-peer/b"};
  const std::vector<std::string> just_other{"node-test-other"};
  auto others = [&] { return (*a)->PeerNames("node-test-other"); };
  for (int i = 0; i < 200 && (peers() != just_b || others() != just_other); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_EQ(peers(), just_b);
  EXPECT_EQ(others(), just_other);
  b.reset();  // b leaves: its participant says so as it goes
  for (int i = 0; i < 200 && !peers().empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_TRUE(peers().empty());
}

TEST(Node, BadDomainsAndZonesAreRefusedByName) {
  auto bad = Node::Create({kMaxDomainId + 1, "node-test", ""});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "dds: domain_id = 233 outside 0..232");
  auto negative = Node::Create(WithDeadline("node-test", -1));
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.status().message().find("command_deadline_ms -1"), std::string::npos) << negative.status().message();
  auto node = Node::Create({kDomain, "node-test", ""});
  ASSERT_TRUE(node.ok());
  auto reader = (*node)->MakeZoneReader<msg::AgentStatus>("a'b");
  ASSERT_FALSE(reader.ok());
  EXPECT_NE(reader.status().message().find("zone_id 'a'b'"), std::string::npos) << reader.status().message();
}

}  // namespace
}  // namespace plugtherm::dds
