// ASHRAE Standard 140 annual runs: the case's ideal thermostat (heat below 20 C, cool above
// 27 C, 1 MW each way) or free float, a whole year of 10-minute steps, and the outputs the
// standard asks for, from hourly-integrated values.
#pragma once

#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::experiment {

struct BestestResult {
  bool free_float = false;
  double heating_mwh = 0, cooling_mwh = 0;
  double peak_heating_kw = 0, peak_cooling_kw = 0;
  int peak_heating_hour = 0, peak_cooling_hour = 0;  // hour of the year, 1..8760
  double t_max_c = 0, t_min_c = 0, t_mean_c = 0;     // hourly means of air temperature
};

BestestResult RunBestest(const building::BuildingSpec& spec, const weather::WeatherSeries& weather, bool free_float,
                         int dt_s = 600);

}  // namespace plugtherm::sim::experiment
