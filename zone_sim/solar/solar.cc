#include "zone_sim/solar/solar.h"

#include <algorithm>
#include <cmath>

namespace plugtherm::sim::solar {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kSolarConstant = 1367.0;  // W/m2

}  // namespace

SunPosition SunAt(int64_t seconds_of_year, double latitude_deg, double longitude_deg, double time_zone_h) {
  const int day = static_cast<int>(seconds_of_year / 86400) % 365 + 1;
  const double hour = static_cast<double>(seconds_of_year % 86400) / 3600.0;
  const double b = 2 * kPi * (day - 1) / 365.0;
  const double eot_min = 229.18 * (0.000075 + 0.001868 * std::cos(b) - 0.032077 * std::sin(b) -
                                   0.014615 * std::cos(2 * b) - 0.04089 * std::sin(2 * b));
  const double decl = 0.006918 - 0.399912 * std::cos(b) + 0.070257 * std::sin(b) - 0.006758 * std::cos(2 * b) +
                      0.000907 * std::sin(2 * b) - 0.002697 * std::cos(3 * b) + 0.00148 * std::sin(3 * b);
  const double solar_hour = hour + (4.0 * (longitude_deg - 15.0 * time_zone_h) + eot_min) / 60.0;
  const double omega = 15.0 * (solar_hour - 12.0) * kDeg;
  const double phi = latitude_deg * kDeg;
  SunPosition s;
  s.day_of_year = day;
  s.declination_rad = decl;
  s.cos_zenith = std::sin(phi) * std::sin(decl) + std::cos(phi) * std::cos(decl) * std::cos(omega);
  const double az = std::atan2(std::sin(omega), std::cos(omega) * std::sin(phi) - std::tan(decl) * std::cos(phi));
  s.azimuth_deg = std::fmod(az / kDeg + 180.0 + 360.0, 360.0);
  return s;
}

SurfaceIrradiance IrradianceOn(const Surface& surface, const SunPosition& sun, double ghi, double dni, double dhi,
                               double ground_reflectance) {
  SurfaceIrradiance r;
  const double beta = surface.tilt_deg * kDeg;
  const double cos_beta = std::cos(beta);
  r.ground_w_m2 = ground_reflectance * ghi * (1.0 - cos_beta) / 2.0;
  const double sin_zenith = std::sqrt(std::max(0.0, 1.0 - sun.cos_zenith * sun.cos_zenith));
  const double cos_incidence = sun.cos_zenith * cos_beta +
                               sin_zenith * std::sin(beta) * std::cos((sun.azimuth_deg - surface.azimuth_deg) * kDeg);
  const bool sun_up = sun.cos_zenith > 0.0175;  // above about 1 degree: Rb is meaningful
  double anisotropy = 0, rb = 0;
  if (sun_up && cos_incidence > 0) {
    r.beam_w_m2 = dni * cos_incidence;
    r.incidence_deg = std::acos(std::min(1.0, cos_incidence)) / kDeg;
    rb = cos_incidence / sun.cos_zenith;
  }
  if (sun_up) {
    const double extraterrestrial = kSolarConstant * (1.0 + 0.033 * std::cos(2 * kPi * sun.day_of_year / 365.0));
    anisotropy = std::clamp(dni / extraterrestrial, 0.0, 1.0);
  }
  r.sky_diffuse_w_m2 = dhi * (anisotropy * rb + (1.0 - anisotropy) * (1.0 + cos_beta) / 2.0);
  return r;
}

}  // namespace plugtherm::sim::solar
