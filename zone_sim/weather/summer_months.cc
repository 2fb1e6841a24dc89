#include "zone_sim/weather/summer_months.h"

#include <array>
#include <limits>

namespace plugtherm::sim::weather {

SummerMonths WarmestHalfYear(const EpwFile& epw) {
  std::array<double, 12> sum{}, count{};
  for (const EpwHour& h : epw.hours) {
    if (h.month < 1 || h.month > 12) continue;
    sum[static_cast<size_t>(h.month - 1)] += h.dry_bulb_c;
    count[static_cast<size_t>(h.month - 1)] += 1;
  }
  std::array<double, 12> mean{};
  for (size_t m = 0; m < 12; ++m) mean[m] = count[m] > 0 ? sum[m] / count[m] : -std::numeric_limits<double>::infinity();
  int best = 0;
  double best_sum = -std::numeric_limits<double>::infinity();
  for (int start = 0; start < 12; ++start) {
    double s = 0;
    for (int k = 0; k < 6; ++k) s += mean[static_cast<size_t>((start + k) % 12)];
    if (s > best_sum) {
      best_sum = s;
      best = start;
    }
  }
  return {best + 1, (best + 5) % 12 + 1};
}

}  // namespace plugtherm::sim::weather
