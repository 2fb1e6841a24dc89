// What PMV needs and a thermostat does not measure: metabolic rate, air speed, clothing by
// season, and mean radiant temperature (taken as the air temperature unless a sensor gives it).
#pragma once

#include <cmath>

#include "core/comfort/pmv.h"

namespace plugtherm::control {

// The |PMV| a step is charged when PMV cannot be computed (inputs outside its model): the end of
// ISO 7730's seven-point scale, the worst comfort there is.
inline constexpr double kAbsPmvWhenUndefined = 3.0;
inline double AbsPmvOrWorst(const Result<double>& pmv) { return pmv.ok() ? std::fabs(*pmv) : kAbsPmvWhenUndefined; }

struct ComfortAssumptions {
  double metabolic_rate_met = 1.2;   // seated office work (ISO 7730 Table B.1)
  double air_speed_m_s = 0.1;        // still indoor air
  double clothing_winter_clo = 1.0;  // ISO 7730 Annex A winter ensemble
  double clothing_summer_clo = 0.5;  // ISO 7730 Annex A summer ensemble
  int summer_first_month = 5;        // May..October wear summer clothing (northern hemisphere);
  int summer_last_month = 10;        // first > last wraps the year end (the south: 11..4)

  // The summer-clothing months, which are also the months a heat pump cools.
  bool IsSummer(int month) const {
    return summer_first_month <= summer_last_month ? month >= summer_first_month && month <= summer_last_month
                                                   : month >= summer_first_month || month <= summer_last_month;
  }
  double ClothingFor(int month) const { return IsSummer(month) ? clothing_summer_clo : clothing_winter_clo; }
  // PMV of the occupants; mean_radiant_c NaN means "use air temperature".
  Result<double> Pmv(double air_c, double rh_pct, double mean_radiant_c, int month) const {
    comfort::PmvInputs in;
    in.air_temp_c = air_c;
    in.mean_radiant_temp_c = std::isnan(mean_radiant_c) ? air_c : mean_radiant_c;
    in.relative_air_speed_m_s = air_speed_m_s;
    in.relative_humidity_pct = rh_pct;
    in.metabolic_rate_met = metabolic_rate_met;
    in.clothing_clo = ClothingFor(month);
    auto r = comfort::ComputePmv(in);
    if (!r.ok()) return r.status();
    return r->pmv;
  }
};

}  // namespace plugtherm::control
