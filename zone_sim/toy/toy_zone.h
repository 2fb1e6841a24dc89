// A deliberately small building for learning tests and the quick demo: two thermal nodes,
// the air (with furniture) and the building mass. Windows and infiltration couple the air to
// outside, walls couple the mass; the sun heats the mass, occupants the air; an ideal heat pump
// acting on the air node heats or cools it to the set-point within its capacity (as the ideal
// load procedure of ISO 13790 does, so a set-point is reached within a step when it can be). Synthetic weather: a daily sine for temperature and a half-sine sun.
// The ISO 13790 simulator of zone_sim/ replaces it for experiments; this one exists so that
// core/ can be shown to learn without any data files.
#pragma once

#include <cstdint>

namespace plugtherm::sim::toy {

struct ToyWeather {
  double mean_c = 8.0;        // daily mean outdoor temperature
  double amplitude_c = 4.0;   // half the daily swing, minimum at 05:00
  double day_to_day_c = 2.0;  // amplitude of a slow 7-day wave on top
  double peak_solar_w_m2 = 450.0;
  double dew_point_c = 4.0;

  double OutdoorC(int64_t t_s) const;
  double SolarWm2(int64_t t_s) const;
};

struct ToyZoneParams {
  double air_capacity_j_k = 1.0e6;   // air and furniture
  double mass_capacity_j_k = 15e6;   // walls, floor, ceiling
  double air_mass_w_k = 600.0;       // surface convection and radiation
  double air_outdoor_w_k = 60.0;     // windows and infiltration
  double mass_outdoor_w_k = 50.0;    // opaque envelope
  double solar_aperture_m2 = 3.0;
  double occupant_gain_w = 300.0; // during occupancy
  double hvac_capacity_w = 5000.0;
  double moisture_gain_pa = 300.0; // indoor vapour pressure excess while occupied
};

struct ToyStepResult {
  double indoor_c;
  double indoor_rh_pct;
  double electricity_kwh;
};

class ToyZone {
 public:
  ToyZone(ToyZoneParams params, ToyWeather weather, double initial_c)
      : p_(params), w_(weather), air_c_(initial_c), mass_c_(initial_c) {}

  // Advances from t_s by dt_s with the HVAC on (towards setpoint_c) or off.
  ToyStepResult Step(int64_t t_s, int dt_s, bool hvac_on, double setpoint_c, bool occupied);
  double indoor_c() const { return air_c_; }
  double indoor_rh_pct(bool occupied, int64_t t_s) const;
  const ToyWeather& weather() const { return w_; }

 private:
  ToyZoneParams p_;
  ToyWeather w_;
  double air_c_;
  double mass_c_;
};

// Heat pump coefficient of performance from outdoor temperature (a typical air-source curve).
double HeatingCop(double outdoor_c);
double CoolingCop(double outdoor_c);

}  // namespace plugtherm::sim::toy
