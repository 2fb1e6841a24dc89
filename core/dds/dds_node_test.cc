// Two nodes on loopback (DDS domain 209): samples reach the reader of their topic, a zone reader
// gets its own zone only, and a bad domain or zone is refused before anything is created.
#include "core/dds/dds_node.h"

#include <algorithm>
#include <gtest/gtest.h>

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

TEST(Node, BadDomainsAndZonesAreRefusedByName) {
  auto bad = Node::Create({kMaxDomainId + 1, "node-test", ""});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "dds: domain_id = 233 outside 0..232");
  auto node = Node::Create({kDomain, "node-test", ""});
  ASSERT_TRUE(node.ok());
  auto reader = (*node)->MakeZoneReader<msg::AgentStatus>("a'b");
  ASSERT_FALSE(reader.ok());
  EXPECT_NE(reader.status().message().find("zone_id 'a'b'"), std::string::npos) << reader.status().message();
}

}  // namespace
}  // namespace plugtherm::dds
