#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::weather {

WeatherSample WeatherSeries::At(int64_t t) const {
  t %= kSecondsPerYear;
  if (t < 0) t += kSecondsPerYear;
  const auto& hours = epw_.hours;
  const int n = static_cast<int>(hours.size());
  const int64_t mark = t / 3600;  // the hour mark at or before t
  const double frac = static_cast<double>(t % 3600) / 3600.0;
  // Hour mark m (1..8760) is row m - 1; mark 0 is the year's last row.
  const EpwHour& a = hours[static_cast<size_t>((mark - 1 + n) % n)];
  const EpwHour& b = hours[static_cast<size_t>(mark % n)];
  const EpwHour& hour = b;  // the row whose hour (mark, mark + 1] contains t
  auto lerp = [frac](double x, double y) { return x + (y - x) * frac; };
  WeatherSample s;
  s.dry_bulb_c = lerp(a.dry_bulb_c, b.dry_bulb_c);
  s.dew_point_c = lerp(a.dew_point_c, b.dew_point_c);
  s.relative_humidity_pct = lerp(a.relative_humidity_pct, b.relative_humidity_pct);
  s.pressure_pa = lerp(a.pressure_pa, b.pressure_pa);
  s.horizontal_ir_w_m2 = lerp(a.horizontal_ir_wh_m2, b.horizontal_ir_wh_m2);
  s.wind_speed_m_s = lerp(a.wind_speed_m_s, b.wind_speed_m_s);
  s.ghi_w_m2 = hour.ghi_wh_m2;
  s.dni_w_m2 = hour.dni_wh_m2;
  s.dhi_w_m2 = hour.dhi_wh_m2;
  return s;
}

}  // namespace plugtherm::sim::weather
