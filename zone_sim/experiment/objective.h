// The one number that ranks controllers (DESIGN.md section 6): at trade-off tr,
//   J = tr * E / E_rbc + (1 - tr) * P / P_rbc
// with E the energy (its cost when the run has a tariff: EnergyTerm), P the mean |PMV| over occupied steps and E_rbc, P_rbc the means over the
// fixed set-points 20..27 C. Lower is better; the oracle's share of the gain is
// (1 - J) / (1 - J_oracle). Also what a user sees of a set-point trajectory: changes and
// reversals per occupied day.
#pragma once

#include <vector>

#include "zone_sim/experiment/season_run.h"

namespace plugtherm::sim::experiment {

inline constexpr double kAdmissibleShareOver075 = 0.05;  // |PMV| > 0.75 on at most 5 % of occupied steps

struct Normaliser {
  double energy_kwh = 1;  // E_rbc (EUR when billed)
  double abs_pmv = 1;     // P_rbc
};

// J's energy term: what the electricity cost when the run was given a tariff, else its kWh.
inline double EnergyTerm(double energy_kwh, double cost_eur, bool billed) { return billed ? cost_eur : energy_kwh; }

inline double Objective(double tradeoff, double energy_kwh, double abs_pmv, const Normaliser& n) {
  return tradeoff * energy_kwh / n.energy_kwh + (1.0 - tradeoff) * abs_pmv / n.abs_pmv;
}

// Energy and mean |PMV| of zone 0's recorded trajectory over its first `days` days.
struct Window {
  double energy_kwh = 0;
  double cost_eur = 0;
  double mean_abs_pmv = 0;
};
Window FirstDays(const RunResult& r, int days);

struct SetpointMoves {
  double changes_per_day = 0;    // occupied steps whose set-point differs from the step before
  double reversals_per_day = 0;  // a change whose direction is opposite to the previous change's
};
// Of zone 0's recorded trajectory, per day with occupied steps; a day's first step does not count.
SetpointMoves CountMoves(const RunResult& r);

}  // namespace plugtherm::sim::experiment
