// One thermal zone as the simulator steps it: the ISO 13790 5R1C network, a moisture balance
// of the air (infiltration, occupants, optional coil dehumidification while cooling) and a heat
// pump whose electricity follows its COP at the current outdoor temperature.
#pragma once

#include <cmath>
#include <limits>

#include "core/control/frost_protection.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/thermal/iso13790_zone.h"
#include "zone_sim/zone/drivers.h"

namespace plugtherm::sim::zone {

// Heat below heating_setpoint_c, cool above cooling_setpoint_c. Equal values: condition to
// exactly that set-point; Off(): free float.
struct HvacCommand {
  double heating_setpoint_c = -std::numeric_limits<double>::infinity();
  double cooling_setpoint_c = std::numeric_limits<double>::infinity();
  static HvacCommand Off() { return {}; }
  // An idle zone: off, but held at the frost limit (control/frost_protection.h), as every
  // unoccupied hour is in the simulator; the ideal load heats just what keeps it there.
  static HvacCommand FrostProtected() { return {control::kDefaultFrostProtectionC, std::numeric_limits<double>::infinity()}; }
  bool idle() const { return std::isinf(heating_setpoint_c) && std::isinf(cooling_setpoint_c); }
  static HvacCommand Setpoint(double c) { return {c, c}; }
  static HvacCommand Deadband(double heat_below_c, double cool_above_c) { return {heat_below_c, cool_above_c}; }
};

// What the heat pump may do: both, or one direction only (a seasonal unit).
enum class HvacMode { kAuto, kHeatingOnly, kCoolingOnly };

struct ZoneStepResult {
  double air_c, mean_radiant_c, operative_c, relative_humidity_pct;
  double heating_w, cooling_w;  // sensible thermal power delivered (cooling as a positive number)
  double latent_w;              // moisture removed by the coil, as heat
  double electricity_kwh;       // during the step
  // Seconds of the step an on/off heat pump at its capacity runs to deliver this heat: the
  // running time a relay or a radiator valve reports, the only energy clue of a home without a meter.
  double running_s;
};

class Zone {
 public:
  Zone(const building::BuildingSpec& spec, double initial_c);

  // Advances one step of drivers' length. `people` present during the step; `coupling_w`
  // is heat arriving through shared walls from neighbouring zones (added to the air node).
  ZoneStepResult Step(const DriverStep& d, int dt_s, const HvacCommand& cmd, int people, double coupling_w = 0);

  void set_mode(HvacMode mode) { mode_ = mode; }
  HvacMode mode() const { return mode_; }
  double air_c() const { return air_c_; }
  double mean_radiant_c() const { return mrt_c_; }
  double relative_humidity_pct() const { return rh_pct_; }
  const building::BuildingSpec& spec() const { return *spec_; }

 private:
  void StepMoisture(const DriverStep& d, int dt_s, int people, bool cooling, ZoneStepResult& r);

  const building::BuildingSpec* spec_;
  thermal::Iso13790Zone thermal_;
  double air_c_;
  double mrt_c_;
  double humidity_ratio_;
  double rh_pct_ = 50;
  HvacMode mode_ = HvacMode::kAuto;
};

}  // namespace plugtherm::sim::zone
