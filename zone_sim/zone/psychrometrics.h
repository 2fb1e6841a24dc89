// Moist-air relations used by the zone's moisture balance (ASHRAE Fundamentals ch. 1 forms).
#pragma once

#include <algorithm>
#include <cmath>

namespace plugtherm::sim::zone {

// Saturation water-vapour pressure over water, Pa (Magnus form, Alduchov and Eskridge 1996).
inline double SaturationPressurePa(double t_c) { return 610.94 * std::exp(17.625 * t_c / (t_c + 243.04)); }

// Humidity ratio (kg water per kg dry air) of air whose vapour pressure is pv at pressure p.
inline double HumidityRatio(double vapour_pa, double pressure_pa) {
  return 0.621945 * vapour_pa / std::max(pressure_pa - vapour_pa, 1.0);
}

inline double RelativeHumidityPct(double humidity_ratio, double t_c, double pressure_pa) {
  const double pv = humidity_ratio * pressure_pa / (0.621945 + humidity_ratio);
  return std::clamp(100.0 * pv / SaturationPressurePa(t_c), 0.0, 100.0);
}

inline double HumidityRatioAtRh(double rh_pct, double t_c, double pressure_pa) {
  return HumidityRatio(rh_pct / 100.0 * SaturationPressurePa(t_c), pressure_pa);
}

inline constexpr double kLatentHeatJPerKg = 2.45e6;

}  // namespace plugtherm::sim::zone
