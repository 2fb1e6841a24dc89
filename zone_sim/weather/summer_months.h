// Which months are summer in a climate: the six consecutive months, wrapping the year end, whose
// mean dry-bulb temperature is highest. In Athens, Denver and Chicago that is May..October, the
// controllers' default (core/control/comfort_assumptions.h); in the southern hemisphere it wraps
// (November..April). The simulator takes the summer-clothing months, and so the side a heat pump
// works on, from the weather it runs, unless a controller config names them.
#pragma once

#include "zone_sim/weather/epw.h"

namespace plugtherm::sim::weather {

struct SummerMonths {
  int first = 5, last = 10;  // 1..12; first > last wraps the year end
  bool operator==(const SummerMonths&) const = default;
};

// Ties go to the window that starts earliest in the year. A month without hours counts as the
// coldest (never chosen while a full one is warmer).
SummerMonths WarmestHalfYear(const EpwFile& epw);

}  // namespace plugtherm::sim::weather
