#include "zone_sim/experiment/mode_check.h"

#include <algorithm>

#include "zone_sim/zone/zone.h"

namespace plugtherm::sim::experiment {
namespace {

NeededSide Clear(double heat_kwh, double cool_kwh) {
  if (heat_kwh >= kClearNeedKwh && heat_kwh >= 2 * cool_kwh) return NeededSide::kHeating;
  if (cool_kwh >= kClearNeedKwh && cool_kwh >= 2 * heat_kwh) return NeededSide::kCooling;
  return NeededSide::kEither;
}

}  // namespace

std::vector<NeededSide> NeededSides(const building::BuildingSpec& b, const control::ControllerConfig& config,
                                    const zone::Drivers& drivers, const std::vector<int>& people, int64_t first_step,
                                    int days, int64_t steps_per_day) {
  zone::Zone ideal(b, 21.0);  // HvacMode::kAuto: both ways
  std::vector<NeededSide> sides;
  double heat_kwh = 0, cool_kwh = 0;
  const int64_t end = first_step + days * steps_per_day;
  for (int64_t s = 0; s < end && s < static_cast<int64_t>(drivers.steps.size()); ++s) {
    const zone::DriverStep& d = drivers.steps[static_cast<size_t>(s)];
    const LocalSeconds now = zone::kYearStart + d.seconds_of_year;
    const ComfortRange range = config.comfort.IsSummer(ToCivil(now).month) ? kCategoryBSummer : kCategoryBWinter;
    const zone::HvacCommand cmd = config.IsOccupied(now) ? zone::HvacCommand::Deadband(range.low_c, range.high_c)
                                                         : zone::HvacCommand::FrostProtected();
    const zone::ZoneStepResult r = ideal.Step(d, drivers.dt_s, cmd, people[static_cast<size_t>(s)]);
    if (s < first_step) continue;
    heat_kwh += r.heating_w * drivers.dt_s / 3.6e6;
    cool_kwh += r.cooling_w * drivers.dt_s / 3.6e6;
    if ((s - first_step + 1) % steps_per_day != 0) continue;
    sides.push_back(Clear(heat_kwh, cool_kwh));
    heat_kwh = cool_kwh = 0;
  }
  return sides;
}

void WrongModeDays::Observe(int day, bool cooling, NeededSide need) {
  if (day < 0 || static_cast<size_t>(day) >= occupied_.size()) return;
  ++occupied_[static_cast<size_t>(day)];
  const bool against = (need == NeededSide::kHeating && cooling) || (need == NeededSide::kCooling && !cooling);
  wrong_[static_cast<size_t>(day)] += against;
}

int64_t WrongModeDays::Total() const {
  int64_t n = 0;
  for (size_t d = 0; d < occupied_.size(); ++d) n += Wrong(d);
  return n;
}

int64_t WrongModeDays::WorstWeek() const {
  int64_t worst = 0;
  for (size_t week = 0; week < occupied_.size(); week += 7) {
    int64_t n = 0;
    for (size_t d = week; d < std::min(week + 7, occupied_.size()); ++d) n += Wrong(d);
    worst = std::max(worst, n);
  }
  return worst;
}

}  // namespace plugtherm::sim::experiment
