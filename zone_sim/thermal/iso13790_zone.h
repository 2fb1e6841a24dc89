// The ISO 13790:2008 Annex C simple hourly method: a 5-resistance, 1-capacitance network with
// air, surface ("star") and mass nodes, stepped by Crank-Nicolson on the mass node, and the
// standard's ideal-load procedure (C.4) for heating and cooling towards set-points within a
// capacity. Here the step length is a parameter (the standard uses 1 h; we use 10 min).
#pragma once

namespace plugtherm::sim::thermal {

struct Iso13790Params {
  double floor_area_m2 = 0;
  double h_ve_w_k = 0;     // ventilation/infiltration, air node to supply (outdoor) air
  double h_tr_is_w_k = 0;  // air node to surface node
  double h_tr_w_w_k = 0;   // windows, surface node to outdoor
  double h_tr_ms_w_k = 0;  // surface node to mass node
  double h_tr_em_w_k = 0;  // mass node to outdoor
  double c_m_j_k = 0;      // effective internal heat capacity
  double a_m_m2 = 0;       // effective mass area
  double a_t_m2 = 0;       // area of all surfaces facing the zone
};

struct Iso13790Inputs {
  double outdoor_c = 0;       // also the supply air temperature
  double solar_w = 0;         // solar gains entering the zone (windows and opaque parts)
  double internal_conv_w = 0; // convective internal gains, to the air node
  double internal_rad_w = 0;  // radiative internal gains, split like solar
  double heating_setpoint_c = -1e9;  // heat when the air would be below this
  double cooling_setpoint_c = 1e9;   // cool when the air would be above this
  double heating_capacity_w = 0;
  double cooling_capacity_w = 0;     // positive number
};

struct Iso13790Result {
  double air_c, surface_c, mass_c, operative_c, mean_radiant_c;
  double hvac_w;  // > 0 heating, < 0 cooling, delivered to the air node
};

class Iso13790Zone {
 public:
  Iso13790Zone(Iso13790Params params, double initial_c) : p_(params), mass_c_(initial_c) {}

  Iso13790Result Step(const Iso13790Inputs& in, double dt_s);
  const Iso13790Params& params() const { return p_; }

 private:
  // Node temperatures for a given HVAC power, without committing the step.
  Iso13790Result Solve(const Iso13790Inputs& in, double hvac_w, double dt_s) const;

  Iso13790Params p_;
  double mass_c_;
};

}  // namespace plugtherm::sim::thermal
