#include "core/control/week_schedule.h"

#include <gtest/gtest.h>

namespace plugtherm::control {
namespace {

// Monday 4 January 2021, 00:00.
const LocalSeconds kMonday = FromCivil(2021, 1, 4);
LocalSeconds At(int day, int hour, int minute = 0) { return kMonday + day * 86400 + hour * 3600 + minute * 60; }

WeekSchedule Home() {
  auto s = WeekSchedule::Parse("mon-fri 07-09 17-23; sat,SUN 08-23");
  EXPECT_TRUE(s.ok()) << s.status().ToString();
  return s.ok() ? *s : WeekSchedule{};
}

TEST(WeekSchedule, WeekdaysAndWeekendsDiffer) {
  const WeekSchedule home = Home();
  EXPECT_FALSE(home.IsOccupied(At(0, 6, 59)));
  EXPECT_TRUE(home.IsOccupied(At(0, 7)));
  EXPECT_TRUE(home.IsOccupied(At(4, 8, 50)));
  EXPECT_FALSE(home.IsOccupied(At(4, 12)));   // Friday noon: at work
  EXPECT_TRUE(home.IsOccupied(At(5, 12)));    // Saturday noon: at home
  EXPECT_TRUE(home.IsOccupied(At(6, 22, 50)));
  EXPECT_FALSE(home.IsOccupied(At(6, 23)));
  EXPECT_EQ(home.OccupiedHoursPerWeek(), 5 * 8 + 2 * 15);
  // Before 1970 as after: the weekday comes from the same arithmetic.
  EXPECT_TRUE(WeekSchedule::Parse("thu 00-01")->IsOccupied(-7 * 86400 + 60));
}

TEST(WeekSchedule, TextRoundTrips) {
  EXPECT_EQ(Home().ToString(), "mon-fri 07-09 17-23; sat-sun 08-23");
  EXPECT_EQ(WeekSchedule::EveryDay(6, 21).ToString(), "daily 06-21");
  EXPECT_EQ(*WeekSchedule::Parse("daily 06-21"), WeekSchedule::EveryDay(6, 21));
  EXPECT_EQ(*WeekSchedule::Parse("Daily 06-21"), WeekSchedule::EveryDay(6, 21)) << "any case";
  EXPECT_EQ(*WeekSchedule::Parse(Home().ToString()), Home());
  // A range may wrap the week's end; later entries add hours.
  auto wrap = WeekSchedule::Parse("fri-mon 10-12; mon 12-13 00-24");
  ASSERT_TRUE(wrap.ok());
  EXPECT_EQ(wrap->ToString(), "mon 00-24; fri-sun 10-12");
}

TEST(WeekSchedule, BadTextIsRefusedByItsPart) {
  for (const char* text : {"", "  ; ", "weekdays 06-21", "mon", "mon 21-06", "mon 06-25", "mon 6", "mon 06-21-22",
                           "mon-tue-wed 06-21", "mon 0x-09", "mon 06-06"}) {
    auto s = WeekSchedule::Parse(text);
    EXPECT_FALSE(s.ok()) << "'" << text << "'";
  }
  EXPECT_NE(WeekSchedule::Parse("mon 21-06").status().message().find("'21-06'"), std::string::npos);
  EXPECT_NE(WeekSchedule::Parse("weekdays 06-21").status().message().find("'weekdays'"), std::string::npos);
}

TEST(WeekSchedule, LeadUpCrossesMidnightAndTheWeek) {
  const WeekSchedule home = Home();
  EXPECT_TRUE(home.IsLeadUp(At(0, 5), 2));
  EXPECT_TRUE(home.IsLeadUp(At(0, 6, 30), 2));
  EXPECT_FALSE(home.IsLeadUp(At(0, 4, 59), 2));
  EXPECT_FALSE(home.IsLeadUp(At(0, 7), 2));       // occupied is not lead-up
  EXPECT_TRUE(home.IsLeadUp(At(0, 15), 2));       // the evening's
  EXPECT_TRUE(home.IsLeadUp(At(5, 6), 2));        // Saturday starts at 08
  EXPECT_FALSE(home.IsLeadUp(At(5, 5), 2));
  EXPECT_TRUE(home.IsLeadUp(At(6, 23, 30), 8));   // Sunday night to Monday 07
  EXPECT_FALSE(home.IsLeadUp(At(0, 5), 0));
}

TEST(WeekSchedule, PeriodsStartWhereAnEmptyHourEnds) {
  const WeekSchedule home = Home();
  EXPECT_TRUE(home.IsFirstHour(At(0, 7, 50)));
  EXPECT_FALSE(home.IsFirstHour(At(0, 8)));
  EXPECT_TRUE(home.IsFirstHour(At(2, 17)));
  EXPECT_EQ(home.NextPeriodStart(At(0, 10, 15)), At(0, 17));
  EXPECT_EQ(home.NextPeriodStart(At(0, 17)), At(1, 7));      // strictly after
  EXPECT_EQ(home.NextPeriodStart(At(4, 23, 5)), At(5, 8));   // Friday night: Saturday 08
  EXPECT_EQ(WeekSchedule::EveryDay(0, 24).NextPeriodStart(At(0, 3)), -1);  // always occupied
}

}  // namespace
}  // namespace plugtherm::control
