#include "zone_sim/zone/zone.h"

#include <algorithm>
#include <cmath>

#include "zone_sim/zone/psychrometrics.h"

namespace plugtherm::sim::zone {

Zone::Zone(const building::BuildingSpec& spec, double initial_c)
    : spec_(&spec),
      thermal_(spec.ToIso13790(), initial_c),
      air_c_(initial_c),
      mrt_c_(initial_c),
      humidity_ratio_(HumidityRatioAtRh(50, initial_c, 101325)) {}

ZoneStepResult Zone::Step(const DriverStep& d, int dt_s, const HvacCommand& cmd, int people, double coupling_w) {
  const building::BuildingSpec& s = *spec_;
  const double internal = s.constant_gain_w + people * s.occupancy.sensible_w_per_person;
  thermal::Iso13790Inputs in;
  in.outdoor_c = d.outdoor_c;
  in.solar_w = d.solar_gain_w;
  in.internal_conv_w = internal * s.gain_convective_fraction + coupling_w;
  in.internal_rad_w = internal * (1.0 - s.gain_convective_fraction);
  in.heating_setpoint_c = cmd.heating_setpoint_c;
  in.cooling_setpoint_c = cmd.cooling_setpoint_c;
  in.heating_capacity_w = mode_ == HvacMode::kCoolingOnly ? 0.0 : s.hvac.heating_capacity_w;
  in.cooling_capacity_w = mode_ == HvacMode::kHeatingOnly ? 0.0 : s.hvac.cooling_capacity_w;
  const thermal::Iso13790Result t = thermal_.Step(in, dt_s);
  air_c_ = t.air_c;
  mrt_c_ = t.mean_radiant_c;

  ZoneStepResult r{};
  r.air_c = t.air_c;
  r.mean_radiant_c = t.mean_radiant_c;
  r.operative_c = t.operative_c;
  r.heating_w = std::max(t.hvac_w, 0.0);
  r.cooling_w = std::max(-t.hvac_w, 0.0);
  const double cop_h = s.hvac.HeatingCop(d.outdoor_c);
  const double cop_c = s.hvac.CoolingCop(d.outdoor_c);
  StepMoisture(d, dt_s, people, r.cooling_w > 0, r);
  const double electric_w = r.heating_w / cop_h + (r.cooling_w + r.latent_w) / cop_c;
  r.electricity_kwh = electric_w * dt_s / 3.6e6;
  double duty = 0;  // no heat, no division: a capacity may be 0
  if (r.heating_w > 0) duty = r.heating_w / s.hvac.heating_capacity_w;
  else if (r.cooling_w > 0) duty = (r.cooling_w + r.latent_w) / s.hvac.cooling_capacity_w;
  r.running_s = std::clamp(duty, 0.0, 1.0) * dt_s;
  return r;
}

void Zone::StepMoisture(const DriverStep& d, int dt_s, int people, bool cooling, ZoneStepResult& r) {
  const building::BuildingSpec& s = *spec_;
  const double air_mass_kg = s.air_density_kg_m3 * s.volume_m3;
  const double exchange_kg_s = air_mass_kg * s.infiltration_ach / 3600.0;
  const double source_kg_s = people * s.occupancy.moisture_g_h_per_person / 3.6e6;
  // Implicit step of m dW/dt = exchange (W_out - W) + source.
  const double a = air_mass_kg / dt_s;
  double w = (a * humidity_ratio_ + exchange_kg_s * d.outdoor_humidity_ratio + source_kg_s) / (a + exchange_kg_s);
  const double saturated = HumidityRatioAtRh(100, air_c_, d.pressure_pa);
  w = std::min(w, saturated);  // condensation on cold surfaces
  r.latent_w = 0;
  if (cooling && s.dehumidify_above_rh_pct > 0) {
    const double limit = HumidityRatioAtRh(s.dehumidify_above_rh_pct, air_c_, d.pressure_pa);
    if (w > limit) {
      r.latent_w = (w - limit) * air_mass_kg * kLatentHeatJPerKg / dt_s;
      w = limit;
    }
  }
  humidity_ratio_ = w;
  rh_pct_ = RelativeHumidityPct(w, air_c_, d.pressure_pa);
  r.relative_humidity_pct = rh_pct_;
}

}  // namespace plugtherm::sim::zone
