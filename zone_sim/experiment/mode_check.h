// How a year's changeover is judged: which way each day needed a seasonal heat pump to work, and
// on how many days a zone worked the other way.
//
// The need comes from an ideal both-ways unit run beside the zones on the same weather and people:
// it keeps occupied hours inside ISO 7730's category B range for the clothing of the month
// (Table A.5, single office at 1.2 met: 20-24 C at 1.0 clo, 23-26 C at 0.5 clo) and the frost
// limit otherwise. A day needed the side that delivered at least twice the other's heat and at
// least kClearNeedKwh; on any other day neither side is wrong.
#pragma once

#include <cstdint>
#include <vector>

#include "core/control/controller_config.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/zone/drivers.h"

namespace plugtherm::sim::experiment {

inline constexpr double kClearNeedKwh = 0.5;  // thermal, per zone and day
struct ComfortRange {
  double low_c, high_c;
};
inline constexpr ComfortRange kCategoryBWinter{20, 24};
inline constexpr ComfortRange kCategoryBSummer{23, 26};

enum class NeededSide : uint8_t { kEither, kHeating, kCooling };

// One side per scored day: steps [first_step, first_step + days * steps_per_day) of `drivers`,
// the reference zone stepped from step 0 so that it enters the first day warmed up.
std::vector<NeededSide> NeededSides(const building::BuildingSpec& b, const control::ControllerConfig& config,
                                    const zone::Drivers& drivers, const std::vector<int>& people, int64_t first_step,
                                    int days, int64_t steps_per_day);

// A zone's mode in each occupied step of each day; a day is wrong when most of its occupied steps
// worked against a clear need.
class WrongModeDays {
 public:
  explicit WrongModeDays(int days) : wrong_(static_cast<size_t>(days), 0), occupied_(static_cast<size_t>(days), 0) {}
  void Observe(int day, bool cooling, NeededSide need);
  int64_t Total() const;
  int64_t WorstWeek() const;  // the most wrong days in one of the 7-day blocks from the first day

 private:
  bool Wrong(size_t day) const { return 2 * wrong_[day] > occupied_[day]; }
  std::vector<int> wrong_, occupied_;
};

}  // namespace plugtherm::sim::experiment
