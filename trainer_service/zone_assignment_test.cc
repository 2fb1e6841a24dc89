#include "trainer_service/zone_assignment.h"

#include <algorithm>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <map>

namespace plugtherm::trainer {
namespace {

std::vector<std::string> Zones(int n) {
  std::vector<std::string> z;
  for (int i = 0; i < n; ++i) z.push_back(fmt::format("zone{}", i));
  return z;
}

std::map<std::string, std::string> Assign(const std::vector<std::string>& zones, const std::vector<std::string>& trainers) {
  std::map<std::string, std::string> owner;
  for (const auto& z : zones) owner[z] = OwnerOf(z, trainers);
  return owner;
}

TEST(ZoneAssignment, SpreadsZonesEvenlyWhateverTheOrderOfTheIds) {
  const auto zones = Zones(64);
  const auto a = Assign(zones, {"trainer0", "trainer1", "trainer2"});
  EXPECT_EQ(a, Assign(zones, {"trainer2", "trainer0", "trainer1"}));
  std::map<std::string, int> count;
  for (const auto& [z, t] : a) ++count[t];
  ASSERT_EQ(count.size(), 3u);
  // 64 / 3 = 21.3 each; a binomial's 3 sigma is 11.3 zones either way.
  for (const auto& [t, n] : count) {
    EXPECT_GE(n, 10) << t;
    EXPECT_LE(n, 33) << t;
  }
}

TEST(ZoneAssignment, WhenATrainerLeavesOnlyItsZonesMoveAndTheyComeBack) {
  const auto zones = Zones(64);
  const std::vector<std::string> all{"trainer0", "trainer1", "trainer2"};
  const auto before = Assign(zones, all);
  const auto without1 = Assign(zones, {"trainer0", "trainer2"});
  int moved = 0;
  for (const auto& z : zones) {
    if (before.at(z) == "trainer1") {
      EXPECT_NE(without1.at(z), "trainer1");
      ++moved;
    } else {
      EXPECT_EQ(without1.at(z), before.at(z)) << z << " moved though its trainer stayed";
    }
  }
  EXPECT_GT(moved, 0);
  EXPECT_EQ(Assign(zones, all), before);
}

TEST(ZoneAssignment, OneTrainerServesEveryZone) {
  for (const auto& z : Zones(20)) EXPECT_EQ(OwnerOf(z, {"solo"}), "solo");
}

TEST(ZoneAssignment, ATrainerIdFollowsTheZoneIdRule) {
  EXPECT_TRUE(ValidateTrainerId("gateway-2").ok());
  for (const char* bad : {"", "a/b", "two words", "a__b"}) {
    const Status s = ValidateTrainerId(bad);
    EXPECT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.message().find("trainer id"), std::string::npos) << s.message();
  }
}

}  // namespace
}  // namespace plugtherm::trainer
