// Weather at any instant of a typical year, from an EPW file.
//
// Time is seconds since 1 January 00:00 local standard time, wrapping every 365 days.
// Temperature, humidity, pressure and sky infrared are interpolated linearly between hour marks
// (the value at 00:00 on 1 January is the last row's, since the year wraps); radiation is the
// mean of the hour that contains the instant (EPW radiation is a total over the preceding hour).
#pragma once

#include <cstdint>

#include "zone_sim/weather/epw.h"

namespace plugtherm::sim::weather {

inline constexpr int64_t kSecondsPerYear = 365LL * 86400;

struct WeatherSample {
  double dry_bulb_c, dew_point_c, relative_humidity_pct, pressure_pa;
  double horizontal_ir_w_m2;
  double ghi_w_m2, dni_w_m2, dhi_w_m2;
  double wind_speed_m_s;
};

class WeatherSeries {
 public:
  explicit WeatherSeries(EpwFile epw) : epw_(std::move(epw)) {}
  WeatherSample At(int64_t seconds_of_year) const;
  const EpwLocation& location() const { return epw_.location; }
  const EpwFile& epw() const { return epw_; }

 private:
  EpwFile epw_;
};

}  // namespace plugtherm::sim::weather
