#include "zone_sim/building/building_spec.h"

#include <algorithm>
#include <fmt/format.h>

#include "core/control/controller_config_keys.h"
#include "core/util/range_check.h"
#include "core/util/toml_keys.h"

namespace plugtherm::sim::building {
namespace {

constexpr double kKelvin = 273.15;

// Lift below 5 K is taken as 5 K: real machines do not approach the Carnot limit there.
double Lift(double hot_c, double cold_c) { return std::max(hot_c - cold_c, 5.0); }

void ReadOrientation(TomlKeys& r, solar::Surface& s) {
  r.Number("tilt_deg", s.tilt_deg, 0, 180);
  r.Number("azimuth_deg", s.azimuth_deg, 0, 360);
}

const toml::table* SubTable(const toml::table& root, const char* key) {
  const toml::node* n = root.get(key);
  return n ? n->as_table() : nullptr;
}

// Calls read(reader, index) for every table of the array of tables `key` ([[key]] in TOML).
template <typename ReadOne>
Status ForEachTable(const toml::table& root, const char* key, const std::string& file, ReadOne read) {
  const toml::node* n = root.get(key);
  if (n == nullptr) return Status::Ok();
  const toml::array* arr = n->as_array();
  if (!arr) return Status::InvalidArgument(fmt::format("{}: [[{}]] must be an array of tables", file, key));
  for (size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = (*arr)[i].as_table();
    if (!t) return Status::InvalidArgument(fmt::format("{}: [[{}]] entries must be tables", file, key));
    TomlKeys r(*t, file, fmt::format("{}[{}]", key, i));
    if (Status st = read(r, i); !st.ok()) return st;
  }
  return Status::Ok();
}

// The keys an opaque element and a window share.
template <typename Element>
void ReadElement(TomlKeys& r, Element& e) {
  r.String("name", e.name, true);
  r.Number("area_m2", e.area_m2, 0, 1e5, true);
  r.Number("u_w_m2k", e.u_w_m2k, 0, 10, true);
  ReadOrientation(r, e.orientation);
  r.Number("external_resistance_m2k_w", e.external_resistance_m2k_w, 0, 1);
  r.Number("sky_view_factor", e.sky_view_factor, 0, 1);
}

Status ReadSurfaces(const toml::table& root, const std::string& file, BuildingSpec& spec) {
  Status opaque = ForEachTable(root, "opaque", file, [&](TomlKeys& r, size_t) {
    OpaqueSurface s;
    ReadElement(r, s);
    r.Bool("sunlit", s.sunlit);
    r.Number("solar_absorptance", s.solar_absorptance, 0, 1);
    if (Status st = r.Finish(); !st.ok()) return st;
    spec.opaque.push_back(s);
    return Status::Ok();
  });
  if (!opaque.ok()) return opaque;
  return ForEachTable(root, "window", file, [&](TomlKeys& r, size_t i) {
    Window w;
    ReadElement(r, w);
    r.Numbers("shgc_angle_deg", w.shgc_angle_deg);
    r.Numbers("shgc", w.shgc);
    r.Number("shgc_diffuse", w.shgc_diffuse, 0, 1);
    if (Status st = r.Finish(); !st.ok()) return st;
    if (w.shgc.empty() || w.shgc.size() != w.shgc_angle_deg.size())
      return Status::InvalidArgument(fmt::format("{}: window[{}] needs shgc and shgc_angle_deg of equal length", file, i));
    if (!std::is_sorted(w.shgc_angle_deg.begin(), w.shgc_angle_deg.end()))
      return Status::InvalidArgument(fmt::format("{}: window[{}].shgc_angle_deg must increase", file, i));
    spec.windows.push_back(w);
    return Status::Ok();
  });
}

Status ReadSpec(const toml::table& root, const std::string& file, BuildingSpec& spec) {
  TomlKeys top(root, file, "building");
  top.String("name", spec.name, true);
  top.Number("floor_area_m2", spec.floor_area_m2, 1, 1e5, true);
  top.Number("volume_m3", spec.volume_m3, 1, 1e6, true);
  top.Number("ground_reflectance", spec.ground_reflectance, 0, 1);
  top.Number("infiltration_ach", spec.infiltration_ach, 0, 20);
  top.Number("air_density_kg_m3", spec.air_density_kg_m3, 0.5, 1.5);
  top.Number("air_heat_capacity_j_kgk", spec.air_heat_capacity_j_kgk, 900, 1100);
  top.Number("mass_capacity_j_k", spec.mass_capacity_j_k, 1, 1e10, true);
  top.Number("mass_area_m2", spec.mass_area_m2, 0.1, 1e6, true);
  top.Number("internal_area_m2", spec.internal_area_m2, 0.1, 1e6, true);
  top.Number("h_is_w_m2k", spec.h_is_w_m2k, 0.1, 50);
  top.Number("window_solar_loss_fraction", spec.window_solar_loss_fraction, 0, 1);
  top.Number("shared_wall_area_m2", spec.shared_wall_area_m2, 0, 1e5);
  top.Number("shared_wall_u_w_m2k", spec.shared_wall_u_w_m2k, 0, 10);
  top.Number("constant_gain_w", spec.constant_gain_w, 0, 1e6);
  top.Number("gain_convective_fraction", spec.gain_convective_fraction, 0, 1);
  top.Number("dehumidify_above_rh_pct", spec.dehumidify_above_rh_pct, 0, 100);
  top.Number("comfort_winter_low_c", spec.comfort_winter_low_c, 10, 35);
  top.Number("comfort_winter_high_c", spec.comfort_winter_high_c, 10, 35);
  top.Number("comfort_summer_low_c", spec.comfort_summer_low_c, 10, 35);
  top.Number("comfort_summer_high_c", spec.comfort_summer_high_c, 10, 35);
  top.Table("opaque");
  top.Table("window");
  top.Table("hvac");
  top.Table("occupancy");
  if (Status s = top.Finish(); !s.ok()) return s;
  if (spec.mass_area_m2 >= spec.internal_area_m2)
    return Status::InvalidArgument(file + ": mass_area_m2 must be below internal_area_m2");

  if (const toml::table* t = SubTable(root, "hvac")) {
    TomlKeys r(*t, file, "hvac");
    HeatPump& h = spec.hvac;
    r.Bool("seasonal", h.seasonal);
    r.Number("heating_capacity_w", h.heating_capacity_w, 0, 1e7);
    r.Number("cooling_capacity_w", h.cooling_capacity_w, 0, 1e7);
    r.Number("heating_carnot_fraction", h.heating_carnot_fraction, 0, 1);
    r.Number("heating_supply_c", h.heating_supply_c, 20, 80);
    r.Number("cooling_carnot_fraction", h.cooling_carnot_fraction, 0, 1);
    r.Number("cooling_evaporator_c", h.cooling_evaporator_c, -10, 20);
    r.Number("min_cop", h.min_cop, 0.5, 20);
    r.Number("max_cop", h.max_cop, 0.5, 20);
    if (Status s = r.Finish(); !s.ok()) return s;
  }
  if (const toml::table* t = SubTable(root, "occupancy")) {
    spec.occupied_schedule = true;
    TomlKeys r(*t, file, "occupancy");
    Occupancy& o = spec.occupancy;
    control::ReadWeekScheduleKeys(r, "week", "from_hour", "until_hour", o.week);
    r.Integer("min_people", o.min_people, 0, 1000);
    r.Integer("max_people", o.max_people, 0, 1000);
    r.Number("sensible_w_per_person", o.sensible_w_per_person, 0, 500);
    r.Number("moisture_g_h_per_person", o.moisture_g_h_per_person, 0, 1000);
    if (Status s = r.Finish(); !s.ok()) return s;
    if (o.max_people < o.min_people) return Status::InvalidArgument(file + ": occupancy.max_people < min_people");
  }
  return ReadSurfaces(root, file, spec);
}

// What each key's range cannot say alone: orderings, tables and the 5R1C network the spec
// implies (a zero conductance or a negative h_tr_em gives NaN temperatures, not an error).
Status ValidateSpec(const BuildingSpec& b) {
  const HeatPump& h = b.hvac;
  if (Status s = CheckRanges({{"infiltration_ach", b.infiltration_ach, 0.01, 20},
                              {"hvac.max_cop", h.max_cop, h.min_cop, 20},
                              {"comfort_winter_high_c", b.comfort_winter_high_c, b.comfort_winter_low_c + 0.1, 35},
                              {"comfort_summer_high_c", b.comfort_summer_high_c, b.comfort_summer_low_c + 0.1, 35}},
                             b.source_file);
      !s.ok())
    return s;
  for (size_t i = 0; i < b.windows.size(); ++i) {
    const Window& w = b.windows[i];
    for (size_t j = 0; j < w.shgc.size(); ++j) {
      const std::string angle = fmt::format("window[{}].shgc_angle_deg[{}]", i, j);
      const std::string shgc = fmt::format("window[{}].shgc[{}]", i, j);
      if (Status s = CheckRanges({{angle.c_str(), w.shgc_angle_deg[j], 0, 90}, {shgc.c_str(), w.shgc[j], 0, 1}}, b.source_file);
          !s.ok())
        return s;
    }
  }
  const double opaque_ua = b.OpaqueUa();
  const double h_tr_ms = 9.1 * b.mass_area_m2;  // as ToIso13790
  if (!(opaque_ua > 0 && opaque_ua < h_tr_ms))
    return Status::InvalidArgument(fmt::format(
        "{}: the opaque surfaces' UA ({} W/K) must be above 0 and below 9.1 * mass_area_m2 ({} W/K), else h_tr_em is not positive",
        b.source_file, opaque_ua, h_tr_ms));
  return Status::Ok();
}

}  // namespace

double Window::ShgcAt(double incidence_deg) const {
  if (incidence_deg <= shgc_angle_deg.front()) return shgc.front();
  for (size_t i = 1; i < shgc_angle_deg.size(); ++i) {
    if (incidence_deg <= shgc_angle_deg[i]) {
      const double f = (incidence_deg - shgc_angle_deg[i - 1]) / (shgc_angle_deg[i] - shgc_angle_deg[i - 1]);
      return shgc[i - 1] + f * (shgc[i] - shgc[i - 1]);
    }
  }
  return shgc.back();
}

double HeatPump::HeatingCop(double outdoor_c) const {
  if (heating_carnot_fraction <= 0) return 1.0;
  const double cop = heating_carnot_fraction * (heating_supply_c + kKelvin) / Lift(heating_supply_c, outdoor_c);
  return std::clamp(cop, min_cop, max_cop);
}

double HeatPump::CoolingCop(double outdoor_c) const {
  if (cooling_carnot_fraction <= 0) return 1.0;
  // Heat leaves the evaporator and is rejected to outdoor air through a 10 K condenser approach.
  const double condenser_c = outdoor_c + 10.0;
  const double cop = cooling_carnot_fraction * (cooling_evaporator_c + kKelvin) / Lift(condenser_c, cooling_evaporator_c);
  return std::clamp(cop, min_cop, max_cop);
}

double BuildingSpec::OpaqueUa() const {
  double ua = 0;
  for (const auto& s : opaque) ua += s.u_w_m2k * s.area_m2;
  return ua;
}

double BuildingSpec::WindowUa() const {
  double ua = 0;
  for (const auto& w : windows) ua += w.u_w_m2k * w.area_m2;
  return ua;
}

thermal::Iso13790Params BuildingSpec::ToIso13790() const {
  thermal::Iso13790Params p;
  p.floor_area_m2 = floor_area_m2;
  p.h_ve_w_k = air_density_kg_m3 * air_heat_capacity_j_kgk * volume_m3 * infiltration_ach / 3600.0;
  p.h_tr_is_w_k = h_is_w_m2k * internal_area_m2;
  p.h_tr_w_w_k = WindowUa();
  p.h_tr_ms_w_k = 9.1 * mass_area_m2;  // ISO 13790 12.2.2
  p.h_tr_em_w_k = 1.0 / (1.0 / OpaqueUa() - 1.0 / p.h_tr_ms_w_k);
  p.c_m_j_k = mass_capacity_j_k;
  p.a_m_m2 = mass_area_m2;
  p.a_t_m2 = internal_area_m2;
  return p;
}

Result<BuildingSpec> LoadBuildingSpec(const std::string& path) {
  auto root = ParseTomlFile(path);
  if (!root.ok()) return root.status();
  BuildingSpec spec;
  spec.source_file = path;
  if (Status s = ReadSpec(*root, path, spec); !s.ok()) return s;
  if (spec.opaque.empty()) return Status::InvalidArgument(path + ": at least one [[opaque]] surface is required");
  if (Status s = ValidateSpec(spec); !s.ok()) return s;
  return spec;
}

}  // namespace plugtherm::sim::building
