// When a zone is occupied, hour by hour over the week: the controller's schedule (what it
// controls, when it may warm up, when a manual target ends) and the simulated building's
// people. Written as text, so that one rule reads it from a TOML key, a flag or the simulator:
//
//   "daily 06-21"                          every day, 06:00 until 21:00 (the paper's office)
//   "mon-fri 07-09 17-23; sat,sun 08-23"   days, then one or more hour spans [from-until)
//
// Days are mon..sun (any case), a range "mon-fri" (which may wrap, "fri-mon"), a comma list, or
// "daily"; an entry's spans add to what earlier entries gave the same days. Hours are 0..24.
// Times are local (LocalSeconds): the week begins on Monday 00:00.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/util/clock.h"
#include "core/util/status.h"

namespace plugtherm::control {

class WeekSchedule {
 public:
  static constexpr int kHoursPerWeek = 7 * 24;

  // Every day [from_hour, until_hour); the hours are clamped into 0..24 (callers check them
  // first: Parse, or the range rule of the keys that give them).
  static WeekSchedule EveryDay(int from_hour, int until_hour);
  // The text above; errors name the part that is wrong. At least one hour must be occupied.
  static Result<WeekSchedule> Parse(std::string_view text);

  bool IsOccupied(LocalSeconds t) const { return HourOfWeek(WeekHour(t)); }
  // Not occupied, and one of the next `hours` hours is (ControllerConfig::precondition_hours).
  bool IsLeadUp(LocalSeconds t, int hours) const;
  // t lies in the first hour of an occupied period (occupied, and the hour before it is not).
  bool IsFirstHour(LocalSeconds t) const;
  // The first whole hour after `t` at which an occupied period begins, within a week; or -1.
  LocalSeconds NextPeriodStart(LocalSeconds t) const;
  int OccupiedHoursPerWeek() const;

  // The canonical text: days with the same hours grouped ("mon-fri 06-21; sat 08-12"), "daily"
  // when all seven are alike. Parse(ToString()) gives the same schedule.
  std::string ToString() const;
  bool operator==(const WeekSchedule& other) const { return days_ == other.days_; }

 private:
  // 0 = Monday 00:00 .. 167 = Sunday 23:00.
  static int WeekHour(LocalSeconds t);
  bool HourOfWeek(int week_hour) const;

  std::array<uint32_t, 7> days_{};  // bit h of day d (0 = Monday): hour h is occupied
};

}  // namespace plugtherm::control
