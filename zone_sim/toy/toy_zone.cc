#include "zone_sim/toy/toy_zone.h"

#include <algorithm>
#include <cmath>

namespace plugtherm::sim::toy {
namespace {

constexpr double kPi = 3.14159265358979323846;

double SaturationPa(double t_c) { return 610.94 * std::exp(17.625 * t_c / (t_c + 243.04)); }

double HourOfDay(int64_t t_s) { return static_cast<double>(((t_s % 86400) + 86400) % 86400) / 3600.0; }

}  // namespace

double ToyWeather::OutdoorC(int64_t t_s) const {
  const double hour = HourOfDay(t_s);
  const double day = static_cast<double>(t_s) / 86400.0;
  return mean_c - amplitude_c * std::cos(2 * kPi * (hour - 5.0) / 24.0) + day_to_day_c * std::sin(2 * kPi * day / 7.0);
}

double ToyWeather::SolarWm2(int64_t t_s) const {
  const double hour = HourOfDay(t_s);
  if (hour < 6 || hour > 18) return 0.0;
  return peak_solar_w_m2 * std::sin(kPi * (hour - 6.0) / 12.0);
}

double HeatingCop(double outdoor_c) { return std::clamp(3.0 + 0.08 * (outdoor_c - 7.0), 1.5, 5.0); }
double CoolingCop(double outdoor_c) { return std::clamp(3.5 - 0.08 * (outdoor_c - 27.0), 1.5, 6.0); }

double ToyZone::indoor_rh_pct(bool occupied, int64_t) const {
  const double vapour = SaturationPa(w_.dew_point_c) + (occupied ? p_.moisture_gain_pa : 0.0);
  return std::clamp(100.0 * vapour / SaturationPa(air_c_), 5.0, 100.0);
}

ToyStepResult ToyZone::Step(int64_t t_s, int dt_s, bool hvac_on, double setpoint_c, bool occupied) {
  constexpr int kSubstep = 60;
  double electricity_j = 0;
  for (int elapsed = 0; elapsed < dt_s; elapsed += kSubstep) {
    const int64_t t = t_s + elapsed;
    const double dt = std::min(kSubstep, dt_s - elapsed);
    const double outdoor = w_.OutdoorC(t);
    const double solar = w_.SolarWm2(t) * p_.solar_aperture_m2;
    const double internal = occupied ? p_.occupant_gain_w : 0.0;
    // Implicit Euler on both nodes. The mass equation gives Tm' = alpha + beta * Ta'.
    const double cm = p_.mass_capacity_j_k / dt, ca = p_.air_capacity_j_k / dt;
    const double d = cm + p_.air_mass_w_k + p_.mass_outdoor_w_k;
    const double alpha = (cm * mass_c_ + p_.mass_outdoor_w_k * outdoor + solar) / d;
    const double beta = p_.air_mass_w_k / d;
    // Air: (ca + Ham + Hao - Ham beta) Ta' = ca Ta + Ham alpha + Hao To + internal + Q.
    const double lhs = ca + p_.air_mass_w_k + p_.air_outdoor_w_k - p_.air_mass_w_k * beta;
    const double rhs = ca * air_c_ + p_.air_mass_w_k * alpha + p_.air_outdoor_w_k * outdoor + internal;
    double q = 0;
    if (hvac_on) q = std::clamp(lhs * setpoint_c - rhs, -p_.hvac_capacity_w, p_.hvac_capacity_w);
    air_c_ = (rhs + q) / lhs;
    mass_c_ = alpha + beta * air_c_;
    const double cop = q >= 0 ? HeatingCop(outdoor) : CoolingCop(outdoor);
    electricity_j += std::fabs(q) / cop * dt;
  }
  return {air_c_, indoor_rh_pct(occupied, t_s + dt_s), electricity_j / 3.6e6};
}

}  // namespace plugtherm::sim::toy
