#include "zone_sim/experiment/bestest.h"

#include <algorithm>
#include <limits>

#include "zone_sim/zone/drivers.h"
#include "zone_sim/zone/zone.h"

namespace plugtherm::sim::experiment {

BestestResult RunBestest(const building::BuildingSpec& spec, const weather::WeatherSeries& weather, bool free_float,
                         int dt_s) {
  const int steps_per_hour = 3600 / dt_s;
  const int64_t steps = 8760LL * steps_per_hour;
  const zone::HvacCommand cmd = free_float ? zone::HvacCommand::Off() : zone::HvacCommand::Deadband(20.0, 27.0);
  // One warm-up year brings the mass to its periodic state (the standard's runs start warm too).
  const zone::Drivers drivers = zone::BuildDrivers(spec, weather, 0, steps, dt_s);
  zone::Zone z(spec, 20.0);
  for (const auto& d : drivers.steps) z.Step(d, dt_s, cmd, 0);

  BestestResult r;
  r.free_float = free_float;
  r.t_max_c = -std::numeric_limits<double>::infinity();
  r.t_min_c = std::numeric_limits<double>::infinity();
  double heat_j = 0, cool_j = 0, hour_heat = 0, hour_cool = 0, hour_temp = 0, temp_sum = 0;
  for (int64_t i = 0; i < steps; ++i) {
    const zone::ZoneStepResult s = z.Step(drivers.steps[static_cast<size_t>(i)], dt_s, cmd, 0);
    heat_j += s.heating_w * dt_s;
    cool_j += s.cooling_w * dt_s;
    hour_heat += s.heating_w / steps_per_hour;
    hour_cool += s.cooling_w / steps_per_hour;
    hour_temp += s.air_c / steps_per_hour;
    if ((i + 1) % steps_per_hour == 0) {
      const int hour = static_cast<int>((i + 1) / steps_per_hour);
      if (hour_heat / 1000 > r.peak_heating_kw) { r.peak_heating_kw = hour_heat / 1000; r.peak_heating_hour = hour; }
      if (hour_cool / 1000 > r.peak_cooling_kw) { r.peak_cooling_kw = hour_cool / 1000; r.peak_cooling_hour = hour; }
      r.t_max_c = std::max(r.t_max_c, hour_temp);
      r.t_min_c = std::min(r.t_min_c, hour_temp);
      temp_sum += hour_temp;
      hour_heat = hour_cool = hour_temp = 0;
    }
  }
  r.heating_mwh = heat_j / 3.6e9;
  r.cooling_mwh = cool_j / 3.6e9;
  r.t_mean_c = temp_sum / 8760.0;
  return r;
}

}  // namespace plugtherm::sim::experiment
