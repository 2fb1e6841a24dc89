#include "zone_sim/experiment/report.h"

#include <cmath>
#include <fmt/format.h>
#include <fstream>

namespace plugtherm::sim::experiment {

nlohmann::json ToJson(const Kpis& k) {
  nlohmann::json j = {{"energy_kwh", k.energy_kwh},
                      {"energy_kwh_m2", k.energy_kwh_m2},
                      {"cost_eur", k.cost_eur},
                      {"mean_abs_pmv", k.mean_abs_pmv},
                      {"frac_abs_pmv_gt_0_5", k.frac_abs_pmv_gt_0_5},
                      {"frac_abs_pmv_gt_0_75", k.frac_abs_pmv_gt_0_75},
                      {"discomfort_kh", k.discomfort_kh},
                      {"occupied_steps", k.occupied_steps},
                      {"retrains", k.retrains},
                      {"terminal_events", k.terminal_events},
                      {"msatd", k.msatd},
                      {"network_decisions", k.network_decisions},
                      {"network_departures", k.network_departures},
                      {"model_decisions", k.model_decisions},
                      // Results never hold NaN: null when the run had no unoccupied step.
                      {"min_indoor_unoccupied_c", std::isfinite(k.min_indoor_unoccupied_c) ? nlohmann::json(k.min_indoor_unoccupied_c)
                                                                                            : nlohmann::json(nullptr)}};
  if (k.changeover) {
    j["mode_changes"] = k.mode_changes;
    j["wrong_mode_days"] = k.wrong_mode_days;
    j["worst_week_wrong_mode_days"] = k.worst_week_wrong_mode_days;
  }
  return j;
}

nlohmann::json RunToJson(const RunOptions& o, const RunResult& r) {
  nlohmann::json j = ToJson(r.total);
  j["seed"] = r.seed;
  j["controller"] = o.controller.text;
  j["tradeoff"] = o.config.tradeoff;
  j["precondition_hours"] = o.config.precondition_hours;
  // The building's week when it has one (PlanZones gives it to every controller).
  j["occupancy"] = (o.building->occupied_schedule ? o.building->occupancy.week : o.config.occupancy).ToString();
  // The summer-clothing months (first > last wraps the year end): the climate's warm half
  // unless the controller config names them.
  j["summer_months"] = {o.config.comfort.summer_first_month, o.config.comfort.summer_last_month};
  j["season"] = ToString(o.season);
  j["days"] = o.days > 0 ? std::min(o.days, SeasonDays(o.season)) : SeasonDays(o.season);
  j["zones"] = o.zones;
  j["building"] = o.building->name;
  j["weather"] = o.weather->epw().name;
  j["tariff"] = tariff::BillingSource(o.tariff);
  // BOPTEST's own KPIs (its kpi_calculator), so a run sits beside BOPTEST results: total cost
  // and energy per m2 of floor, and thermal discomfort in K h per zone.
  const double floor_m2 = o.building->floor_area_m2 * static_cast<double>(std::max(1, o.zones));
  j["boptest"] = {{"cost_tot", r.total.cost_eur / floor_m2},
                  {"ener_tot", r.total.energy_kwh / floor_m2},
                  {"tdis_tot", r.total.discomfort_kh / static_cast<double>(std::max(1, o.zones))}};
  j["wall_seconds"] = r.wall_seconds;
  j["threads"] = r.threads;
  j["distributed"] = r.distributed;
  if (r.distributed) {
    j["setpoint_misses"] = r.setpoint_misses;
    j["restarts"] = r.restarts;
  }
  nlohmann::json per_zone = nlohmann::json::array();
  for (const Kpis& k : r.per_zone) per_zone.push_back(ToJson(k));
  if (!r.occupants.empty()) {
    // Zone by zone, each with its own occupant; the totals are their sums and means.
    std::vector<int64_t> weeks(r.occupants.front().overrides_per_week.size(), 0);
    double own = 0;
    for (size_t i = 0; i < r.occupants.size() && i < per_zone.size(); ++i) {
      const occupants::OccupantReport& o = r.occupants[i];
      per_zone[i]["overrides_per_week"] = o.overrides_per_week;
      per_zone[i]["occupant_mean_abs_own_pmv"] = o.mean_abs_own_pmv;
      per_zone[i]["learnt_preference"] = r.learnt_preference[i];
      for (size_t w = 0; w < weeks.size() && w < o.overrides_per_week.size(); ++w) weeks[w] += o.overrides_per_week[w];
      own += o.mean_abs_own_pmv / static_cast<double>(r.occupants.size());
    }
    j["occupant_preference"] = r.occupants.front().preference;
    j["overrides_per_week"] = weeks;
    j["occupant_mean_abs_own_pmv"] = own;
    j["learnt_preference"] = r.learnt_preference.front();
  }
  j["per_zone"] = per_zone;
  return j;
}

namespace {

Status CheckFiniteAt(const nlohmann::json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    return Status::Internal(fmt::format("result {} is {}: not written", where.empty() ? "/" : where, j.get<double>()));
  if (j.is_object())
    for (const auto& [k, v] : j.items())
      if (Status s = CheckFiniteAt(v, where + "/" + k); !s.ok()) return s;
  if (j.is_array())
    for (size_t i = 0; i < j.size(); ++i)
      if (Status s = CheckFiniteAt(j[i], fmt::format("{}/{}", where, i)); !s.ok()) return s;
  return Status::Ok();
}

}  // namespace

Status CheckFinite(const nlohmann::json& j) { return CheckFiniteAt(j, ""); }

Status WriteJson(const std::string& path, const nlohmann::json& j) {
  if (Status s = CheckFinite(j); !s.ok()) return Status::Internal(path + ": " + s.message());
  return WriteText(path, j.dump(2) + "\n");
}

Status WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) return Status::IoError(fmt::format("cannot write {}", path));
  out << text;
  out.close();
  if (!out) return Status::IoError(fmt::format("writing {} failed", path));
  return Status::Ok();
}

Status WriteTrajectoryCsv(const std::string& path, const RunResult& r) {
  std::string text = "time,outdoor_c,ghi_w_m2,air_c,mean_radiant_c,rh_pct,pmv,setpoint_c,energy_kwh,occupied,source\n";
  for (const TrajectoryPoint& p : r.trajectory) {
    const CivilTime c = ToCivil(p.time);
    text += fmt::format("{:04}-{:02}-{:02}T{:02}:{:02},{:.2f},{:.1f},{:.3f},{:.3f},{:.2f},{:.4f},{},{:.5f},{},{}\n", c.year,
                        c.month, c.day, c.hour, c.minute, p.outdoor_c, p.ghi_w_m2, p.air_c, p.mean_radiant_c, p.rh_pct,
                        p.pmv, std::isfinite(p.setpoint_c) ? fmt::format("{:.1f}", p.setpoint_c) : "", p.energy_kwh,
                        p.occupied ? 1 : 0, control::ToString(p.source));
  }
  return WriteText(path, text);
}

}  // namespace plugtherm::sim::experiment
