#include "edge_agent/sources/price.h"

#include <gtest/gtest.h>

namespace plugtherm::edge {
namespace {

PriceConfig NordPool() { return {"homeassistant/sensor/nordpool/state", "state", "today", "tomorrow", 0}; }

std::string Day(double from, double step) {
  std::string out = "[";
  for (int h = 0; h < 24; ++h) out += (h ? "," : "") + std::to_string(from + step * h);
  return out + "]";
}

TEST(Price, TheNowAndTheHoursAheadOfANordPoolSensor) {
  PriceState p;
  const LocalSeconds evening = FromCivil(2026, 12, 21, 20, 30);
  EXPECT_EQ(p.Now(evening, 0), std::nullopt);
  const std::string payload =
      R"({"state": 0.31, "today": )" + Day(0.10, 0.01) + R"(, "tomorrow": )" + Day(0.50, 0.01) + "}";
  ASSERT_TRUE(p.Offer(payload, NordPool(), evening).ok());
  EXPECT_EQ(p.Now(evening, 0), 0.31);
  const std::vector<double> ahead = p.Ahead(evening);
  ASSERT_EQ(ahead.size(), 24u);
  EXPECT_NEAR(ahead[0], 0.30, 1e-9) << "20:00 today";
  EXPECT_NEAR(ahead[4], 0.50, 1e-9) << "00:00 tomorrow";
  EXPECT_NEAR(ahead[23], 0.69, 1e-9) << "19:00 tomorrow";
  // The next morning, yesterday's tomorrow is today, and nothing is known beyond it.
  const std::vector<double> morning = p.Ahead(FromCivil(2026, 12, 22, 6, 10));
  ASSERT_EQ(morning.size(), 18u);
  EXPECT_NEAR(morning[0], 0.56, 1e-9);
  EXPECT_TRUE(p.Ahead(FromCivil(2026, 12, 24, 6, 0)).empty());
  EXPECT_EQ(p.Now(evening + 7200, 3600), std::nullopt) << "older than max_age_s";
}

TEST(Price, TomorrowIsOptionalAPlainPayloadIsTheNow) {
  PriceState p;
  const LocalSeconds noon = FromCivil(2026, 12, 21, 12, 0);
  ASSERT_TRUE(p.Offer(R"({"state": 0.2, "today": )" + Day(0.1, 0) + R"(, "tomorrow": []})", NordPool(), noon).ok());
  EXPECT_EQ(p.Ahead(noon).size(), 12u);
  ASSERT_TRUE(p.Offer("0.27", PriceConfig{"t", "", "", "", 0}, noon).ok());
  EXPECT_EQ(p.Now(noon, 0), 0.27);
  EXPECT_TRUE(p.Ahead(noon).empty());
}

TEST(Price, BadPricesAreRefusedByFieldAndHour) {
  PriceState p;
  const LocalSeconds noon = FromCivil(2026, 12, 21, 12, 0);
  ASSERT_TRUE(p.Offer("0.25", PriceConfig{"t", "", "", "", 0}, noon).ok());
  std::string today = Day(0.1, 0);
  today.replace(today.find("0.100000", 20), 8, "250.0000");  // EUR/MWh by mistake, hour 2 or so
  auto s = p.Offer(R"({"state": 0.2, "today": )" + today + "}", NordPool(), noon);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'today' hour"), std::string::npos) << s.message();
  EXPECT_FALSE(p.Offer(R"({"state": 120.5})", NordPool(), noon).ok()) << "EUR/MWh";
  EXPECT_FALSE(p.Offer(R"({"state": 0.2, "today": [0.1, 0.2]})", NordPool(), noon).ok()) << "not 24 hours";
  EXPECT_FALSE(p.Offer(R"({"state": "unavailable"})", NordPool(), noon).ok());
  EXPECT_EQ(p.Now(noon, 0), 0.25) << "a refused message changes nothing";
}

}  // namespace
}  // namespace plugtherm::edge
