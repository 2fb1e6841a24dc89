#include "edge_agent/sources/reading_set.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace plugtherm::edge {
namespace {

class ReadingSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("plugtherm_iio_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    Write("in_temp_input", "21375\n");
    Write("in_humidityrelative_input", "48250\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void Write(const std::string& file, const std::string& text) { std::ofstream(dir_ / file) << text; }
  ReadingSourceConfig Iio(control::Reading r) {
    ReadingSourceConfig c;
    c.reading = r;
    c.kind = SourceKind::kIio;
    c.device = dir_.string();
    return c;
  }
  static ReadingSourceConfig Mqtt(control::Reading r, const std::string& topic, const std::string& field, double max_age = 0) {
    ReadingSourceConfig c;
    c.reading = r;
    c.kind = SourceKind::kMqtt;
    c.topic = topic;
    c.field = field;
    c.max_age_s = max_age;
    return c;
  }
  std::filesystem::path dir_;
};

TEST_F(ReadingSetTest, IioMilliUnitsBecomeDegreesAndPercent) {
  ReadingSet set({Iio(control::Reading::kIndoorC), Iio(control::Reading::kIndoorRhPct)}, 60);
  EXPECT_TRUE(set.DrivesSteps());
  control::Observation o;
  ASSERT_TRUE(set.Fill(o, 100).ok());
  EXPECT_DOUBLE_EQ(o.indoor_c, 21.375);
  EXPECT_DOUBLE_EQ(o.indoor_rh_pct, 48.25);
}

TEST_F(ReadingSetTest, VanishedOrGarbageFileHoldsThatReadingOnly) {
  ReadingSet set({Iio(control::Reading::kIndoorC), Iio(control::Reading::kIndoorRhPct)}, 60);
  std::filesystem::remove(dir_ / "in_temp_input");
  control::Observation o;
  Status s = set.Fill(o, 100);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("indoor_c: iio " + (dir_ / "in_temp_input").string() + ": cannot read"), std::string::npos) << s.message();
  EXPECT_TRUE(std::isnan(o.indoor_c));
  EXPECT_DOUBLE_EQ(o.indoor_rh_pct, 48.25);
  Write("in_temp_input", "twenty\n");
  EXPECT_NE(set.Fill(o, 100).message().find("'twenty' is not a number"), std::string::npos);
  Write("in_temp_input", "250000\n");  // 250 C: the shared plausibility rule refuses it
  EXPECT_NE(set.Fill(o, 100).message().find("implausible reading: indoor_c = 250 outside -20..60"), std::string::npos);
}

TEST_F(ReadingSetTest, MqttFieldPathStalenessAndBadPayloads) {
  ReadingSet set({Mqtt(control::Reading::kOutdoorC, "z2m/outdoor", "sensor.temperature", 30),
                  Mqtt(control::Reading::kSolarWm2, "ha/solar", "")},
                 600);
  EXPECT_FALSE(set.DrivesSteps());
  EXPECT_EQ(set.Topics(), (std::vector<std::string>{"z2m/outdoor", "ha/solar"}));
  control::Observation o;
  EXPECT_NE(set.Fill(o, 0).message().find("no message yet"), std::string::npos);
  EXPECT_TRUE(set.Offer("z2m/outdoor", R"({"sensor": {"temperature": -3.5}})", 10).ok());
  EXPECT_TRUE(set.Offer("ha/solar", "\"412\"", 10).ok());  // Home Assistant states are strings
  EXPECT_TRUE(set.Offer("other/topic", "garbage", 10).ok());
  ASSERT_TRUE(set.Fill(o, 20).ok());
  EXPECT_EQ(o.outdoor_c, -3.5);
  EXPECT_EQ(o.solar_w_m2, 412);
  // Refused payloads keep the last good value.
  for (const char* bad : {"not json", R"({"sensor": {}})", R"({"sensor": {"temperature": "warm"}})", "[1, 2]"})
    EXPECT_FALSE(set.Offer("z2m/outdoor", bad, 25).ok()) << bad;
  ASSERT_TRUE(set.Fill(o, 39).ok());
  EXPECT_EQ(o.outdoor_c, -3.5);
  Status stale = set.Fill(o, 41);
  EXPECT_NE(stale.message().find("outdoor_c: mqtt z2m/outdoor sensor.temperature: stale, 31 s old (limit 30 s)"), std::string::npos)
      << stale.message();
  EXPECT_TRUE(std::isnan(o.outdoor_c));
}

TEST_F(ReadingSetTest, CumulativeMeterGivesTheStepsEnergy) {
  ReadingSourceConfig meter = Mqtt(control::Reading::kEnergyKwh, "plug/energy", "energy");
  meter.cumulative = true;
  ReadingSet set({meter}, 600);
  control::Observation o;
  ASSERT_TRUE(set.Offer("plug/energy", R"({"energy": 120.5})", 0).ok());
  EXPECT_FALSE(set.Fill(o, 1).ok());  // the first total: no difference yet
  ASSERT_TRUE(set.Offer("plug/energy", R"({"energy": 120.75})", 2).ok());
  ASSERT_TRUE(set.Fill(o, 3).ok());
  EXPECT_DOUBLE_EQ(o.energy_kwh, 0.25);
  ASSERT_TRUE(set.Offer("plug/energy", R"({"energy": 0.5})", 4).ok());
  EXPECT_NE(set.Fill(o, 5).message().find("meter reset"), std::string::npos);
}

}  // namespace
}  // namespace plugtherm::edge
