#include "zone_sim/weather/epw.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::weather {
namespace {

const std::string kAthens = std::string(PLUGTHERM_TEST_DATA_DIR) + "/weather/GRC_Athens.167160_IWEC.epw";
const std::string kDenver = std::string(PLUGTHERM_TEST_DATA_DIR) + "/weather/725650TYCST.epw";

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// Replaces field `column` (1-based) of line `line` (1-based).
std::vector<std::string> WithField(std::vector<std::string> lines, size_t line, int column, const std::string& value) {
  std::string& l = lines[line - 1];
  size_t start = 0;
  for (int c = 1; c < column; ++c) start = l.find(',', start) + 1;
  const size_t end = l.find(',', start);
  l = l.substr(0, start) + value + (end == std::string::npos ? "" : l.substr(end));
  return lines;
}

Result<EpwFile> Parse(const std::vector<std::string>& lines) {
  std::istringstream in(Join(lines));
  return ParseEpw(in, "test.epw");
}

TEST(Epw, ReadsTheShippedFiles) {
  auto athens = ReadEpw(kAthens);
  ASSERT_TRUE(athens.ok()) << athens.status().ToString();
  EXPECT_EQ(athens->hours.size(), 8760u);
  EXPECT_NEAR(athens->location.latitude_deg, 37.90, 1e-9);
  EXPECT_NEAR(athens->location.time_zone_h, 2.0, 1e-9);
  auto denver = ReadEpw(kDenver);
  ASSERT_TRUE(denver.ok()) << denver.status().ToString();
  EXPECT_NEAR(denver->location.longitude_deg, -104.65, 1e-9);
  // Shared SOURCES.md: annual mean dry bulb 10.88 C, GHI 1670 kWh/m2.
  double t = 0, ghi = 0;
  for (const auto& h : denver->hours) { t += h.dry_bulb_c / 8760; ghi += h.ghi_wh_m2 / 1000; }
  EXPECT_NEAR(t, 10.88, 0.01);
  EXPECT_NEAR(ghi, 1670, 1.0);
}

TEST(Epw, NamesLineAndFieldOfABadNumber) {
  auto r = Parse(WithField(Lines(kAthens), 42, 7, "abc"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), Status::Code::kCorruption);
  EXPECT_NE(r.status().message().find("test.epw line 42 field 7 (dry bulb temperature)"), std::string::npos)
      << r.status().message();
}

TEST(Epw, RefusesMissingValueCodes) {
  auto r = Parse(WithField(Lines(kAthens), 100, 14, "9999"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("line 100 field 14"), std::string::npos) << r.status().message();
}

TEST(Epw, RefusesADewPointAboveTheDryBulb) {
  auto r = Parse(WithField(WithField(Lines(kAthens), 50, 7, "10.0"), 50, 8, "12.0"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("line 50 field 8 (dew point temperature): 12 C is above the dry bulb 10 C"),
            std::string::npos)
      << r.status().message();
  EXPECT_TRUE(Parse(WithField(WithField(Lines(kAthens), 50, 7, "10.0"), 50, 8, "10.1")).ok());  // rounding
}

TEST(Epw, RefusesShortRowsTruncatedFilesAndDisorder) {
  auto lines = Lines(kAthens);
  auto short_row = lines;
  short_row[20] = "1999,1,1,13,60";
  auto r = Parse(short_row);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("line 21"), std::string::npos);

  auto truncated = lines;
  truncated.resize(5000);
  r = Parse(truncated);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("expected 8760"), std::string::npos);

  auto swapped = lines;
  std::swap(swapped[10], swapped[11]);
  r = Parse(swapped);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("line 11"), std::string::npos) << r.status().message();
}

TEST(Epw, RefusesABadLocation) {
  auto lines = Lines(kAthens);
  lines[0] = "NOT A LOCATION";
  EXPECT_FALSE(Parse(lines).ok());
  EXPECT_FALSE(ReadEpw("/no/such/file.epw").ok());
}

TEST(WeatherSeries, InterpolatesStatesAndHoldsRadiation) {
  auto epw = ReadEpw(kDenver);
  ASSERT_TRUE(epw.ok());
  const EpwHour h1 = epw->hours[0], h2 = epw->hours[1], h13 = epw->hours[12];
  const WeatherSeries w(std::move(epw).value());
  EXPECT_DOUBLE_EQ(w.At(3600).dry_bulb_c, h1.dry_bulb_c);  // 01:00 is row 1's value
  EXPECT_NEAR(w.At(5400).dry_bulb_c, (h1.dry_bulb_c + h2.dry_bulb_c) / 2, 1e-9);
  EXPECT_DOUBLE_EQ(w.At(12 * 3600 + 600).ghi_w_m2, h13.ghi_wh_m2);  // 12:10 lies in hour 13
  EXPECT_DOUBLE_EQ(w.At(12 * 3600 + 3000).ghi_w_m2, h13.ghi_wh_m2);
  EXPECT_DOUBLE_EQ(w.At(0).dry_bulb_c, w.epw().hours.back().dry_bulb_c);  // the year wraps
  EXPECT_DOUBLE_EQ(w.At(kSecondsPerYear + 3600).dry_bulb_c, h1.dry_bulb_c);
}

}  // namespace
}  // namespace plugtherm::sim::weather
