// A building zone as data: envelope, windows, thermal mass, gains, occupancy, moisture and
// HVAC, read from a TOML file under zone_sim/data/buildings/ (the keys are documented in
// zone_sim/data/buildings/README.md). Unknown keys and out-of-range values are errors that name
// the file and the key.
#pragma once

#include <string>
#include <vector>

#include "core/control/week_schedule.h"
#include "core/util/status.h"
#include "zone_sim/solar/solar.h"
#include "zone_sim/thermal/iso13790_zone.h"

namespace plugtherm::sim::building {

struct OpaqueSurface {
  std::string name;
  double area_m2 = 0;
  double u_w_m2k = 0;
  solar::Surface orientation;
  bool sunlit = true;               // false for a raised floor's underside
  double solar_absorptance = 0.6;
  double external_resistance_m2k_w = 0.04;  // R_se
  double sky_view_factor = 0.5;     // F_r: 1 roof, 0.5 wall
};

struct Window {
  std::string name;
  double area_m2 = 0;
  double u_w_m2k = 0;
  solar::Surface orientation;
  std::vector<double> shgc_angle_deg;  // incidence angle table
  std::vector<double> shgc;            // SHGC at those angles
  double shgc_diffuse = 0.6;
  double external_resistance_m2k_w = 0.04;
  double sky_view_factor = 0.5;
  double ShgcAt(double incidence_deg) const;
};

struct HeatPump {
  // Seasonal: the unit only heats in the heating season and only cools in the cooling season,
  // as users set split units (and as the paper's RBCs use "a single heating set-point in
  // winter, a respective cooling set-point in summer"). Otherwise it does both all year.
  bool seasonal = false;
  double heating_capacity_w = 1e6;
  double cooling_capacity_w = 1e6;
  // COP = carnot_fraction * T_sink / (T_sink - T_source), clamped to [min_cop, max_cop];
  // heating sinks into water at heating_supply_c, cooling sources from an evaporator at
  // cooling_evaporator_c. A carnot_fraction of 0 means an ideal system (report loads, COP 1).
  double heating_carnot_fraction = 0;
  double heating_supply_c = 35;
  double cooling_carnot_fraction = 0;
  double cooling_evaporator_c = 7;
  double min_cop = 1.0;
  double max_cop = 7.0;
  double HeatingCop(double outdoor_c) const;
  double CoolingCop(double outdoor_c) const;
};

struct Occupancy {
  // Keys week (control/week_schedule.h's text) or from_hour + until_hour (every day alike).
  control::WeekSchedule week = control::WeekSchedule::EveryDay(6, 21);
  int min_people = 1;
  int max_people = 1;  // people present each hour: seeded uniform in [min, max]
  double sensible_w_per_person = 75;  // ISO 7730 1.2 met seated, sensible part
  double moisture_g_h_per_person = 66;
};

struct BuildingSpec {
  std::string name;
  std::string source_file;
  double floor_area_m2 = 0;
  double volume_m3 = 0;
  double ground_reflectance = 0.2;
  double infiltration_ach = 0.5;
  double air_density_kg_m3 = 1.2;
  double air_heat_capacity_j_kgk = 1005;
  double mass_capacity_j_k = 0;
  double mass_area_m2 = 0;
  double internal_area_m2 = 0;  // A_t
  double h_is_w_m2k = 3.45;     // ISO 13790 12.2.2
  // Share of the solar radiation entering through windows that leaves again through them
  // (ASHRAE 140 gives 3.5 % for cases 600/900).
  double window_solar_loss_fraction = 0;
  double constant_gain_w = 0;   // continuous internal gains
  double gain_convective_fraction = 0.5;
  bool occupied_schedule = false;
  Occupancy occupancy;
  double dehumidify_above_rh_pct = 0;  // 0: no coil dehumidification
  double comfort_winter_low_c = 20, comfort_winter_high_c = 24;  // EN 15251 category II
  double comfort_summer_low_c = 23, comfort_summer_high_c = 26;
  // Walls shared with the neighbouring zones when several zones run side by side in a row.
  double shared_wall_area_m2 = 0;
  double shared_wall_u_w_m2k = 0;
  std::vector<OpaqueSurface> opaque;
  std::vector<Window> windows;
  HeatPump hvac;

  // The ISO 13790 5R1C conductances and capacity this spec implies.
  thermal::Iso13790Params ToIso13790() const;
  double OpaqueUa() const;
  double WindowUa() const;
};

Result<BuildingSpec> LoadBuildingSpec(const std::string& path);

}  // namespace plugtherm::sim::building
