#include "zone_sim/thermal/iso13790_zone.h"

#include <algorithm>

namespace plugtherm::sim::thermal {

Iso13790Result Iso13790Zone::Solve(const Iso13790Inputs& in, double hvac_w, double dt_s) const {
  const Iso13790Params& p = p_;
  const double theta_e = in.outdoor_c, theta_sup = in.outdoor_c;
  // Gains to the three nodes (ISO 13790 C.2, with the radiative internal part treated as solar).
  const double radiant = in.internal_rad_w + in.solar_w;
  const double phi_ia = in.internal_conv_w;
  const double phi_m = p.a_m_m2 / p.a_t_m2 * radiant;
  const double phi_st = (1.0 - p.a_m_m2 / p.a_t_m2 - p.h_tr_w_w_k / (9.1 * p.a_t_m2)) * radiant;

  const double h1 = 1.0 / (1.0 / p.h_ve_w_k + 1.0 / p.h_tr_is_w_k);
  const double h2 = h1 + p.h_tr_w_w_k;
  const double h3 = 1.0 / (1.0 / h2 + 1.0 / p.h_tr_ms_w_k);
  const double phi_mtot = phi_m + p.h_tr_em_w_k * theta_e +
                          h3 * (phi_st + p.h_tr_w_w_k * theta_e + h1 * ((phi_ia + hvac_w) / p.h_ve_w_k + theta_sup)) / h2;
  const double cap = p.c_m_j_k / dt_s;
  const double mass_end = (mass_c_ * (cap - 0.5 * (h3 + p.h_tr_em_w_k)) + phi_mtot) / (cap + 0.5 * (h3 + p.h_tr_em_w_k));
  const double mass_mean = 0.5 * (mass_end + mass_c_);
  const double surface = (p.h_tr_ms_w_k * mass_mean + phi_st + p.h_tr_w_w_k * theta_e +
                          h1 * (theta_sup + (phi_ia + hvac_w) / p.h_ve_w_k)) /
                         (p.h_tr_ms_w_k + p.h_tr_w_w_k + h1);
  const double air = (p.h_tr_is_w_k * surface + p.h_ve_w_k * theta_sup + phi_ia + hvac_w) / (p.h_tr_is_w_k + p.h_ve_w_k);
  Iso13790Result r;
  r.air_c = air;
  r.surface_c = surface;
  r.mass_c = mass_end;
  r.operative_c = 0.3 * air + 0.7 * surface;
  // theta_op = (theta_air + theta_mrt) / 2, so the surface node gives the radiant temperature.
  r.mean_radiant_c = 2.0 * r.operative_c - air;
  r.hvac_w = hvac_w;
  return r;
}

Iso13790Result Iso13790Zone::Step(const Iso13790Inputs& in, double dt_s) {
  Iso13790Result r = Solve(in, 0.0, dt_s);
  double target = 0;
  bool conditioned = false;
  if (r.air_c < in.heating_setpoint_c && in.heating_capacity_w > 0) {
    target = in.heating_setpoint_c;
    conditioned = true;
  } else if (r.air_c > in.cooling_setpoint_c && in.cooling_capacity_w > 0) {
    target = in.cooling_setpoint_c;
    conditioned = true;
  }
  if (conditioned) {
    // The air temperature is affine in the HVAC power (C.4, with 10 W/m2 as the probe).
    const double probe = 10.0 * p_.floor_area_m2;
    const Iso13790Result probed = Solve(in, probe, dt_s);
    const double needed = probe * (target - r.air_c) / (probed.air_c - r.air_c);
    const double power = std::clamp(needed, -in.cooling_capacity_w, in.heating_capacity_w);
    r = Solve(in, power, dt_s);
  }
  mass_c_ = r.mass_c;
  return r;
}

}  // namespace plugtherm::sim::thermal
