// What the outside does to a zone, step by step, independent of how it is controlled:
// outdoor air, humidity, sun on every surface turned into solar gains (ISO 13790 11.3, with
// the sky's infrared loss from the EPW sky radiation). Computed once per run so that many
// controllers, zones and MPC rollouts reuse it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/util/clock.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::zone {

struct DriverStep {
  int64_t seconds_of_year;   // start of the step
  double outdoor_c;
  double outdoor_rh_pct;
  double outdoor_humidity_ratio;
  double pressure_pa;
  double ghi_w_m2;           // what a thermostat's outdoor sensor would report
  double solar_gain_w;       // into the zone, net of the sky's infrared loss
};

struct Drivers {
  int dt_s = 600;
  std::vector<DriverStep> steps;
};

// The simulator's calendar: seconds_of_year count from 1 January of this (non-leap) year, so a
// step's local time, and so its weekday, is kYearStart + seconds_of_year.
inline const LocalSeconds kYearStart = FromCivil(2021, 1, 1);

// n steps of dt_s from start_s (seconds of the year, local standard time).
Drivers BuildDrivers(const building::BuildingSpec& spec, const weather::WeatherSeries& weather, int64_t start_s,
                     int64_t n_steps, int dt_s);

}  // namespace plugtherm::sim::zone
