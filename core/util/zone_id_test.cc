#include "core/util/zone_id.h"

#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <vector>

#include "core/util/range_check.h"

namespace plugtherm {
namespace {

TEST(ZoneId, OneRuleForLengthAndCharacters) {
  EXPECT_TRUE(ValidateZoneId("office-2.14").ok());
  EXPECT_TRUE(ValidateZoneId("zone0").ok());
  EXPECT_TRUE(ValidateZoneId(std::string(kMaxZoneIdLength, 'z')).ok());
  EXPECT_NE(ValidateZoneId("").message().find("empty"), std::string::npos);
  EXPECT_NE(ValidateZoneId(std::string(300, 'z')).message().find("zone_id of 300 characters"), std::string::npos);
  for (const char* bad : {"a'b", "a b", "a/b", "a\"b", "z\n", "\xc3\xa9t\xc3\xa9"})
    EXPECT_FALSE(ValidateZoneId(bad).ok()) << bad;
}

// "a.b" and "a_b" would both be "a_b" in Home Assistant's ids if '.' were written '_'; written
// "__" it stays apart, and the ids whose token could equal another's are the ones refused.
TEST(ZoneId, ItsTokenKeepsEveryTwoZonesApart) {
  EXPECT_EQ(ZoneIdToken("office-2.14"), "office-2__14");
  EXPECT_EQ(ZoneIdToken("living_room"), "living_room");
  EXPECT_NE(ZoneIdToken("a.b"), ZoneIdToken("a_b"));
  for (const char* bad : {"a__b", "a._b", "a_.b", "a_."}) {
    Status s = ValidateZoneId(bad);
    EXPECT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.message().find("no '_' doubled or beside '.'"), std::string::npos) << s.message();
  }
  // Every pair of valid ids over a small alphabet: distinct tokens.
  const std::string alphabet = "a._";
  std::vector<std::string> ids, level = {""};
  for (int len = 1; len <= 5; ++len) {
    std::vector<std::string> longer;
    for (const std::string& id : level)
      for (char c : alphabet) longer.push_back(id + c);
    ids.insert(ids.end(), longer.begin(), longer.end());
    level = std::move(longer);
  }
  std::map<std::string, std::string> seen;
  for (const std::string& id : ids) {
    if (!ValidateZoneId(id).ok()) continue;
    auto [it, fresh] = seen.emplace(ZoneIdToken(id), id);
    EXPECT_TRUE(fresh) << id << " and " << it->second << " share " << it->first;
  }
}

TEST(RangeCheck, NamesTheFirstValueOutsideAndRefusesNaN) {
  EXPECT_TRUE(CheckRanges({{"a", 1, 0, 1}, {"b", 0, 0, 1}}).ok());
  Status s = CheckRanges({{"a", 0.5, 0, 1}, {"b", 2, 0, 1}}, "file.toml");
  EXPECT_EQ(s.message(), "file.toml: b = 2 outside 0..1");
  EXPECT_FALSE(CheckRanges({{"a", std::nan(""), 0, 1}}).ok());
  EXPECT_FALSE(CheckRanges({{"a", INFINITY, 0, 1e308}}).ok());
  EXPECT_NE(CheckWholeRanges({{"epochs", 2.5, 1, 10}}).message().find("epochs = 2.5 is not a whole number"), std::string::npos);
  EXPECT_TRUE(CheckWholeRanges({{"epochs", 2, 1, 10}}).ok());
}

}  // namespace
}  // namespace plugtherm
