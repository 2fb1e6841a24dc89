#include "core/tariff/tariff.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace plugtherm::tariff {
namespace {

std::string WriteCsv(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (name + std::to_string(getpid()) + ".csv");
  std::ofstream(path) << text;
  return path.string();
}

// A day/night tariff: 0.30 from 07:00, 0.10 from 22:00 (and before 07:00).
TEST(Tariff, AStepPaysEachPriceForItsShare) {
  const std::string f = WriteCsv("tariff_dn", "time,night_day\n0,0.10\n25200,0.30\n79200,0.10\n86400,0.10\n");
  auto t = Tariff::Load(f);
  ASSERT_TRUE(t.ok()) << t.status().ToString();
  EXPECT_EQ(t->source(), f + ":night_day");
  EXPECT_DOUBLE_EQ(t->MeanEurKwh(0, 600), 0.10);
  EXPECT_DOUBLE_EQ(t->MeanEurKwh(25200, 600), 0.30);
  EXPECT_DOUBLE_EQ(t->MeanEurKwh(25200 - 300, 600), 0.20);  // half night, half day
  // After the last row its price holds to the year's end, and the year wraps.
  EXPECT_DOUBLE_EQ(t->MeanEurKwh(365LL * 86400 - 300, 600), 0.10);
  std::filesystem::remove(f);
}

TEST(Tariff, ColumnsAreChosenByName) {
  const std::string f = WriteCsv("tariff_cols", "time,flat,spot\n0,0.25,-0.05\n900,0.25,0.31\n");
  EXPECT_FALSE(Tariff::Load(f).ok()) << "two price columns and none named";
  auto spot = Tariff::Load(f + ":spot");
  ASSERT_TRUE(spot.ok()) << spot.status().ToString();
  EXPECT_DOUBLE_EQ(spot->MeanEurKwh(0, 900), -0.05);  // negative spot hours are real
  EXPECT_DOUBLE_EQ(spot->MeanEurKwh(900, 900), 0.31);
  Status missing = Tariff::Load(f + ":peak").status();
  EXPECT_NE(missing.message().find("no column 'peak'"), std::string::npos) << missing.message();
  std::filesystem::remove(f);
}

TEST(Tariff, BadFilesAreRefusedNamingTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"price\n0.2\n", "no 'time' column"},
      {"time,p\n0,0.2\n600,abc\n", "line 3 column p"},
      {"time,p\n0,250\n", "line 2 column p"},  // EUR/MWh by mistake
      {"time,p\n0,0.2\n0,0.3\n", "line 3: times must start at 0 and increase"},
      {"time,p\n900,0.2\n", "line 2: times must start at 0"},
      {"time,p\n0.5,0.2\n", "line 2: time is not a whole number"},
      {"time,p\n0,nan\n", "line 2 column p"},
  };
  for (const auto& [text, want] : cases) {
    const std::string f = WriteCsv("tariff_bad", text);
    Status s = Tariff::Load(f).status();
    EXPECT_NE(s.message().find(want), std::string::npos) << text << " -> " << s.message();
    std::filesystem::remove(f);
  }
  EXPECT_EQ(Tariff::Load("/nonexistent/prices.csv").status().code(), Status::Code::kIoError);
}

TEST(Tariff, BoptestsBrusselsProfilesLoad) {
  const std::string f = std::string(PLUGTHERM_SOURCE_DIR) + "/zone_sim/data/prices/boptest_belgium.csv";
  for (const char* column : {"PriceElectricPowerConstant", "PriceElectricPowerDynamic", "PriceElectricPowerHighlyDynamic"}) {
    auto t = Tariff::Load(f + ":" + column);
    ASSERT_TRUE(t.ok()) << t.status().ToString();
  }
  auto constant = Tariff::Load(f + ":PriceElectricPowerConstant");
  EXPECT_DOUBLE_EQ(constant->MeanEurKwh(12345, 600), 0.2535);
  auto day_night = Tariff::Load(f + ":PriceElectricPowerDynamic");
  const double night = day_night->MeanEurKwh(2 * 3600, 600), day = day_night->MeanEurKwh(12 * 3600, 600);
  EXPECT_LT(night, day);
}

}  // namespace
}  // namespace plugtherm::tariff
