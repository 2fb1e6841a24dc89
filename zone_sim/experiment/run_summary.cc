#include "zone_sim/experiment/run_summary.h"

#include <fmt/format.h>

namespace plugtherm::sim::experiment {
namespace {

// Every number of a summary, named once for both directions.
template <typename F>
void ForEachNumber(RunSummary& s, F&& f) {
  Kpis& k = s.total;
  f("energy_kwh", k.energy_kwh);
  f("energy_kwh_m2", k.energy_kwh_m2);
  f("cost_eur", k.cost_eur);
  f("mean_abs_pmv", k.mean_abs_pmv);
  f("frac_abs_pmv_gt_0_5", k.frac_abs_pmv_gt_0_5);
  f("frac_abs_pmv_gt_0_75", k.frac_abs_pmv_gt_0_75);
  f("discomfort_kh", k.discomfort_kh);
  f("msatd", k.msatd);
  f("first_days_energy_kwh", s.first_days.energy_kwh);
  f("first_days_cost_eur", s.first_days.cost_eur);
  f("first_days_mean_abs_pmv", s.first_days.mean_abs_pmv);
  f("changes_per_day", s.moves.changes_per_day);
  f("reversals_per_day", s.moves.reversals_per_day);
  f("wall_seconds", s.wall_seconds);
}

template <typename F>
void ForEachCount(RunSummary& s, F&& f) {
  Kpis& k = s.total;
  f("occupied_steps", k.occupied_steps);
  f("retrains", k.retrains);
  f("terminal_events", k.terminal_events);
  f("network_decisions", k.network_decisions);
  f("network_departures", k.network_departures);
  f("model_decisions", k.model_decisions);
  f("mode_changes", k.mode_changes);
  f("wrong_mode_days", k.wrong_mode_days);
  f("worst_week_wrong_mode_days", k.worst_week_wrong_mode_days);
}

}  // namespace

RunSummary Summarise(const RunResult& r, int first_days) {
  RunSummary s;
  s.total = r.total;
  s.first_days = FirstDays(r, first_days);
  s.moves = CountMoves(r);
  s.wall_seconds = r.wall_seconds;
  return s;
}

nlohmann::json SummaryToJson(const RunSummary& summary) {
  RunSummary s = summary;
  nlohmann::json j;
  ForEachNumber(s, [&](const char* name, double& v) { j[name] = v; });
  ForEachCount(s, [&](const char* name, int64_t& v) { j[name] = v; });
  // The one number that may be NaN (no unoccupied step): null, as in the run's JSON.
  j["min_indoor_unoccupied_c"] = std::isfinite(s.total.min_indoor_unoccupied_c) ? nlohmann::json(s.total.min_indoor_unoccupied_c)
                                                                                : nlohmann::json(nullptr);
  j["changeover"] = s.total.changeover;
  return j;
}

Result<RunSummary> SummaryFromJson(const nlohmann::json& j) {
  RunSummary s;
  std::string bad;
  if (!j.is_object()) return Status::Corruption("run summary: not a JSON object");
  ForEachNumber(s, [&](const char* name, double& v) {
    if (!j.contains(name) || !j[name].is_number()) bad = bad.empty() ? name : bad;
    else v = j[name].get<double>();
  });
  ForEachCount(s, [&](const char* name, int64_t& v) {
    if (!j.contains(name) || !j[name].is_number_integer()) bad = bad.empty() ? name : bad;
    else v = j[name].get<int64_t>();
  });
  if (!bad.empty()) return Status::Corruption(fmt::format("run summary: '{}' missing or not a number", bad));
  const auto min = j.find("min_indoor_unoccupied_c");
  if (min == j.end() || !(min->is_null() || min->is_number()))
    return Status::Corruption("run summary: 'min_indoor_unoccupied_c' missing or not a number or null");
  s.total.min_indoor_unoccupied_c = min->is_null() ? NAN : min->get<double>();
  const auto changeover = j.find("changeover");
  if (changeover == j.end() || !changeover->is_boolean()) return Status::Corruption("run summary: 'changeover' missing or not true/false");
  s.total.changeover = changeover->get<bool>();
  return s;
}

}  // namespace plugtherm::sim::experiment
