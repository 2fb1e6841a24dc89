// Sun position and irradiance on an oriented surface.
//
// Sun position: Spencer's (1971) declination and equation of time, local standard time
// corrected to solar time by longitude and time zone. Sky diffuse on a tilted surface:
// Hay-Davies (circumsolar part by the anisotropy index DNI / extraterrestrial normal,
// the rest isotropic); ground-reflected isotropic with the given reflectance.
// Angles in degrees; surface azimuth clockwise from north (south = 180), tilt from horizontal.
#pragma once

#include <cstdint>

namespace plugtherm::sim::solar {

struct SunPosition {
  double cos_zenith;    // <= 0 when the sun is below the horizon
  double azimuth_deg;   // clockwise from north
  double declination_rad;
  int day_of_year;      // 1..365
};

// seconds_of_year: local standard time since 1 January 00:00.
SunPosition SunAt(int64_t seconds_of_year, double latitude_deg, double longitude_deg, double time_zone_h);

struct Surface {
  double tilt_deg = 90;
  double azimuth_deg = 180;
};

struct SurfaceIrradiance {
  double beam_w_m2 = 0;
  double sky_diffuse_w_m2 = 0;
  double ground_w_m2 = 0;
  double incidence_deg = 90;  // of the beam; 90 when the sun is behind the surface or set
  double total() const { return beam_w_m2 + sky_diffuse_w_m2 + ground_w_m2; }
};

SurfaceIrradiance IrradianceOn(const Surface& surface, const SunPosition& sun, double ghi_w_m2, double dni_w_m2,
                               double dhi_w_m2, double ground_reflectance);

}  // namespace plugtherm::sim::solar
