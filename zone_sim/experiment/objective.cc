#include "zone_sim/experiment/objective.h"

#include <cmath>

namespace plugtherm::sim::experiment {

Window FirstDays(const RunResult& r, int days) {
  Window w;
  if (r.trajectory.empty()) return w;
  const LocalSeconds end = r.trajectory.front().time + static_cast<LocalSeconds>(days) * 86400;
  double pmv_sum = 0;
  int64_t occupied = 0;
  for (const TrajectoryPoint& p : r.trajectory) {
    if (p.time >= end) break;
    w.energy_kwh += p.energy_kwh;
    w.cost_eur += p.cost_eur;
    if (p.occupied && std::isfinite(p.pmv)) {
      pmv_sum += std::fabs(p.pmv);
      ++occupied;
    }
  }
  w.mean_abs_pmv = occupied ? pmv_sum / static_cast<double>(occupied) : 0.0;
  return w;
}

SetpointMoves CountMoves(const RunResult& r) {
  int64_t changes = 0, reversals = 0, days = 0;
  int64_t day = -1;
  double last = NAN;
  int last_direction = 0;
  for (const TrajectoryPoint& p : r.trajectory) {
    if (!p.occupied || !std::isfinite(p.setpoint_c)) continue;
    const int64_t d = p.time / 86400;
    if (d != day) {
      day = d;
      ++days;
      last = p.setpoint_c;
      last_direction = 0;
      continue;
    }
    if (p.setpoint_c == last) continue;
    const int direction = p.setpoint_c > last ? 1 : -1;
    ++changes;
    if (last_direction != 0 && direction != last_direction) ++reversals;
    last_direction = direction;
    last = p.setpoint_c;
  }
  const double n = days ? static_cast<double>(days) : 1.0;
  return {static_cast<double>(changes) / n, static_cast<double>(reversals) / n};
}

}  // namespace plugtherm::sim::experiment
