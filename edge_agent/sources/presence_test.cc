#include "edge_agent/sources/presence.h"

#include <gtest/gtest.h>

namespace plugtherm::edge {
namespace {

TEST(Presence, HomeAssistantAndZigbeeWordsAreUnderstood) {
  for (const char* home : {"home", "ON", "true", "occupied", "detected", "1"}) EXPECT_EQ(*ParsePresence(home, ""), true) << home;
  for (const char* away : {"not_home", "away", "off", "False", "clear", "unoccupied", "0"})
    EXPECT_EQ(*ParsePresence(away, ""), false) << away;
  for (const char* unknown : {"unknown", "unavailable"}) EXPECT_EQ(*ParsePresence(unknown, ""), std::nullopt) << unknown;
  EXPECT_EQ(*ParsePresence(R"({"occupancy": true, "battery": 90})", "occupancy"), true);
  EXPECT_EQ(*ParsePresence(R"({"state": {"person": "not_home"}})", "state.person"), false);
}

TEST(Presence, OtherValuesAreRefusedByName) {
  auto word = ParsePresence("kitchen", "");
  ASSERT_FALSE(word.ok());
  EXPECT_NE(word.status().message().find("'kitchen'"), std::string::npos) << word.status().message();
  EXPECT_FALSE(ParsePresence(R"({"occupancy": [1]})", "occupancy").ok());
  EXPECT_FALSE(ParsePresence(R"({"battery": 90})", "occupancy").ok());
}

TEST(Presence, AStateHoldsUntilTheNextOrItsAge) {
  PresenceState p;
  EXPECT_EQ(p.At(0, 0), std::nullopt) << "no message yet";
  ASSERT_TRUE(p.Offer("home", "", 100).ok());
  EXPECT_EQ(p.At(100 + 86400, 0), true) << "no age limit: it holds";
  EXPECT_EQ(p.At(200, 60), std::nullopt) << "older than max_age_s";
  EXPECT_FALSE(p.Offer("kitchen", "", 150).ok());
  EXPECT_EQ(p.At(150, 60), true) << "a refused report changes nothing";
  ASSERT_TRUE(p.Offer("unavailable", "", 160).ok());
  EXPECT_EQ(p.At(160, 0), std::nullopt);
}

}  // namespace
}  // namespace plugtherm::edge
