#include "zone_sim/zone/drivers.h"

#include <cmath>

#include "zone_sim/solar/solar.h"
#include "zone_sim/zone/psychrometrics.h"

namespace plugtherm::sim::zone {
namespace {

constexpr double kStefanBoltzmann = 5.670374e-8;
constexpr double kExternalRadiativeCoefficient = 4.5;  // h_r = 5 eps, eps = 0.9 (ISO 13790 11.4.6)

double SkyTemperatureC(double horizontal_ir_w_m2) {
  return std::pow(std::max(horizontal_ir_w_m2, 1.0) / kStefanBoltzmann, 0.25) - 273.15;
}

double SolarGain(const building::BuildingSpec& spec, const solar::SunPosition& sun, const weather::WeatherSample& w) {
  const double sky_delta = w.dry_bulb_c - SkyTemperatureC(w.horizontal_ir_w_m2);
  double gain = 0;
  for (const auto& s : spec.opaque) {
    const double rse_ua = s.external_resistance_m2k_w * s.u_w_m2k * s.area_m2;
    if (s.sunlit) {
      const auto irr = solar::IrradianceOn(s.orientation, sun, w.ghi_w_m2, w.dni_w_m2, w.dhi_w_m2, spec.ground_reflectance);
      gain += s.solar_absorptance * rse_ua * irr.total();
      gain -= s.sky_view_factor * rse_ua * kExternalRadiativeCoefficient * sky_delta;
    }
  }
  for (const auto& win : spec.windows) {
    const auto irr = solar::IrradianceOn(win.orientation, sun, w.ghi_w_m2, w.dni_w_m2, w.dhi_w_m2, spec.ground_reflectance);
    gain += (1.0 - spec.window_solar_loss_fraction) * win.area_m2 *
            (win.ShgcAt(irr.incidence_deg) * irr.beam_w_m2 + win.shgc_diffuse * (irr.sky_diffuse_w_m2 + irr.ground_w_m2));
    gain -= win.sky_view_factor * win.external_resistance_m2k_w * win.u_w_m2k * win.area_m2 *
            kExternalRadiativeCoefficient * sky_delta;
  }
  return gain;
}

}  // namespace

Drivers BuildDrivers(const building::BuildingSpec& spec, const weather::WeatherSeries& weather, int64_t start_s,
                     int64_t n_steps, int dt_s) {
  Drivers d;
  d.dt_s = dt_s;
  d.steps.reserve(static_cast<size_t>(n_steps));
  const auto& loc = weather.location();
  for (int64_t i = 0; i < n_steps; ++i) {
    const int64_t t = start_s + i * dt_s;
    const int64_t mid = (t + dt_s / 2) % weather::kSecondsPerYear;
    const weather::WeatherSample w = weather.At(mid);
    const solar::SunPosition sun = solar::SunAt(mid, loc.latitude_deg, loc.longitude_deg, loc.time_zone_h);
    DriverStep s;
    s.seconds_of_year = t % weather::kSecondsPerYear;
    s.outdoor_c = w.dry_bulb_c;
    s.outdoor_rh_pct = w.relative_humidity_pct;
    s.pressure_pa = w.pressure_pa;
    s.outdoor_humidity_ratio = HumidityRatio(SaturationPressurePa(w.dew_point_c), w.pressure_pa);
    s.ghi_w_m2 = w.ghi_w_m2;
    s.solar_gain_w = SolarGain(spec, sun, w);
    d.steps.push_back(s);
  }
  return d;
}

}  // namespace plugtherm::sim::zone
