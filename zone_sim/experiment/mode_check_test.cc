#include "zone_sim/experiment/mode_check.h"

#include <gtest/gtest.h>

#include "core/control/frost_protection.h"
#include "zone_sim/experiment/season_run.h"
#include "zone_sim/weather/epw.h"
#include "zone_sim/weather/summer_months.h"

namespace plugtherm::sim::experiment {
namespace {

const std::string kData = PLUGTHERM_TEST_DATA_DIR;

TEST(WrongModeDays, ADayIsWrongWhenMostOfItWorkedAgainstAClearNeed) {
  WrongModeDays w(15);
  for (int i = 0; i < 10; ++i) w.Observe(0, i < 6, NeededSide::kHeating);  // 6 of 10 cooling: wrong
  for (int i = 0; i < 10; ++i) w.Observe(1, i < 5, NeededSide::kHeating);  // half: not
  for (int i = 0; i < 10; ++i) w.Observe(2, true, NeededSide::kEither);
  for (int i = 0; i < 10; ++i) w.Observe(8, false, NeededSide::kCooling);
  for (int i = 0; i < 10; ++i) w.Observe(9, false, NeededSide::kCooling);
  w.Observe(99, true, NeededSide::kHeating);  // past the season: ignored
  EXPECT_EQ(w.Total(), 3);
  EXPECT_EQ(w.WorstWeek(), 2) << "days 8 and 9 share the second week";
}

struct Place {
  const char* name;
  weather::WeatherSeries weather;
};

weather::EpwFile Read(const std::string& file) {
  auto epw = weather::ReadEpw(kData + "/weather/" + file);
  EXPECT_TRUE(epw.ok()) << epw.status().ToString();
  return std::move(epw).value();
}

// Athens' year half a year on, under a sun mirrored to the south: a southern city whose summer
// wraps the year end.
weather::EpwFile Southern(weather::EpwFile north) {
  weather::EpwFile south = north;
  const size_t n = north.hours.size(), half = n / 2;
  for (size_t i = 0; i < n; ++i) {
    const weather::EpwHour& from = north.hours[(i + half) % n];
    weather::EpwHour& to = south.hours[i];
    const int month = to.month, day = to.day, hour = to.hour;
    to = from;
    to.month = month;
    to.day = day;
    to.hour = hour;
  }
  south.location.latitude_deg = -north.location.latitude_deg;
  south.name = "southern " + north.name;
  return south;
}

RunResult Year(const building::BuildingSpec& office, const weather::WeatherSeries& w, const std::string& controller) {
  RunOptions o;
  o.building = &office;
  o.weather = &w;
  o.season = Season::kYear;
  o.controller = *controllers::ParseControllerSpec(controller);
  const weather::SummerMonths summer = weather::WarmestHalfYear(w.epw());
  o.config.comfort.summer_first_month = summer.first;
  o.config.comfort.summer_last_month = summer.last;
  auto r = RunSeason(o);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  return std::move(r).value();
}

// A year leaves the office's seasonal heat pump to the thermostat's changeover, which reads only
// the room: in Athens, Denver and a southern Athens no week holds more than two days of the wrong
// mode (a mode that never turned would be wrong for months), and the empty office never freezes.
// Athens turns between heating and cooling days every few days in spring and autumn: a mode
// chosen each day from the day before would be wrong on 23 days of the home's year.
TEST(YearRun, TheChangeoverFollowsTheWeatherEverywhere) {
  auto office = building::LoadBuildingSpec(kData + "/buildings/athens_office.toml");
  ASSERT_TRUE(office.ok()) << office.status().ToString();
  ASSERT_TRUE(office->hvac.seasonal);
  const Place places[] = {{"Athens", weather::WeatherSeries(Read("GRC_Athens.167160_IWEC.epw"))},
                          {"Denver", weather::WeatherSeries(Read("725650TYCST.epw"))},
                          {"southern Athens", weather::WeatherSeries(Southern(Read("GRC_Athens.167160_IWEC.epw")))}};
  for (const Place& p : places)
    for (const char* controller : {"rbc:22", "schedule"}) {
      const Kpis k = Year(*office, p.weather, controller).total;
      SCOPED_TRACE(std::string(p.name) + " " + controller);
      EXPECT_TRUE(k.changeover);
      EXPECT_LE(k.worst_week_wrong_mode_days, 2);
      EXPECT_LE(k.wrong_mode_days, 12);
      EXPECT_GE(k.mode_changes, 2);
      EXPECT_LE(k.mode_changes, 60);
      EXPECT_GE(k.min_indoor_unoccupied_c, control::kDefaultFrostProtectionC - 1e-9);
      EXPECT_EQ(k.occupied_steps, 365 * 15 * 6);
    }
}

// The paper's seasons still force the mode, and say nothing of a changeover.
TEST(YearRun, TheSeasonsKeepTheirForcedMode) {
  auto office = building::LoadBuildingSpec(kData + "/buildings/athens_office.toml");
  ASSERT_TRUE(office.ok());
  const weather::WeatherSeries athens(Read("GRC_Athens.167160_IWEC.epw"));
  RunOptions o;
  o.building = &*office;
  o.weather = &athens;
  o.days = 3;
  o.controller = *controllers::ParseControllerSpec("rbc:22");
  auto r = RunSeason(o);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->total.changeover);
  EXPECT_EQ(r->total.mode_changes, 0);
  EXPECT_EQ(SeasonDays(Season::kYear), 365);
  EXPECT_EQ(*ParseSeason("year"), Season::kYear);
  EXPECT_FALSE(ParseSeason("spring").ok());
}

}  // namespace
}  // namespace plugtherm::sim::experiment
