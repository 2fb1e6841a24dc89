#include "zone_sim/experiment/compare_report.h"

#include "zone_sim/experiment/report.h"

#include <cmath>
#include <fmt/format.h>

namespace plugtherm::sim::experiment {
namespace {

// JSON never holds NaN or inf: a missing value is null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json ToJson(const Spread& s) {
  nlohmann::json values = nlohmann::json::array();
  for (double v : s.values) values.push_back(Number(v));
  return {{"mean", Number(s.mean)}, {"min", Number(s.min)}, {"max", Number(s.max)}, {"per_seed", values}};
}

nlohmann::json ToJson(const ControllerRow& r) {
  nlohmann::json j = {{"controller", r.controller},
          {"warm_up_hours", r.warm_up_hours >= 0 ? nlohmann::json(r.warm_up_hours) : nlohmann::json(nullptr)},
          {"j", ToJson(r.j)},
          {"first_week_j", ToJson(r.first_days_j)},
          {"energy_kwh", ToJson(r.energy_kwh)},
          {"cost_eur", ToJson(r.cost_eur)},
          {"mean_abs_pmv", ToJson(r.mean_abs_pmv)},
          {"share_abs_pmv_gt_0_75", ToJson(r.share_over_075)},
          {"setpoint_changes_per_day", ToJson(r.changes_per_day)},
          {"setpoint_reversals_per_day", ToJson(r.reversals_per_day)},
          {"retrains", ToJson(r.retrains)},
          {"learnt_share", ToJson(r.learnt_share)},
          {"network_share", ToJson(r.network_share)},
          {"energy_savings_pct", Number(r.energy_savings_pct)},
          {"comfort_savings_pct", Number(r.comfort_savings_pct)},
          {"oracle_share", Number(r.oracle_share)},
          {"admissible", r.admissible}};
  if (r.changeover) {
    j["wrong_mode_days"] = ToJson(r.wrong_mode_days);
    j["worst_week_wrong_mode_days"] = ToJson(r.worst_week_wrong_mode_days);
  }
  return j;
}

// A year's changeover, one line under the cell's table: each row's days in the wrong mode and
// its worst week's (means over the seeds; the worst week the most of any seed).
std::string ChangeoverLine(const CompareCell& c) {
  std::vector<std::string> parts;
  for (const ControllerRow& row : c.rows)
    if (row.changeover)
      parts.push_back(fmt::format("{} {:.1f} ({:.0f})", row.Label(), row.wrong_mode_days.mean, row.worst_week_wrong_mode_days.max));
  if (parts.empty()) return "";
  return fmt::format("\nDays in the wrong mode over the year (worst week): {}.\n", fmt::join(parts, ", "));
}

}  // namespace

nlohmann::json CompareToJson(const CompareResult& r) {
  nlohmann::json cells = nlohmann::json::array();
  for (const CompareCell& c : r.cells) {
    nlohmann::json rows = nlohmann::json::array();
    for (const ControllerRow& row : c.rows) rows.push_back(ToJson(row));
    const ControllerRow* nfq = c.Find("nfq");
    const ControllerRow* rule = c.Find("pmv-rule");
    cells.push_back({{"season", ToString(c.season)},
                     {"tradeoff", c.tradeoff},
                     {"best_fixed", c.best_fixed},
                     {"best_fixed_j", Number(c.best_fixed_j)},
                     {"schedule_j", Number(c.schedule_j)},
                     {"oracle_j", Number(c.oracle_j)},
                     {"nfq_j_over_best_fixed", Number(nfq ? nfq->j.mean / c.best_fixed_j : NAN)},
                     {"nfq_j_over_rule_alone", Number(nfq && rule ? nfq->j.mean / rule->j.mean : NAN)},
                     {"controllers", rows}});
  }
  return {{"seeds", r.seeds}, {"tariff", r.tariff}, {"wall_seconds", r.wall_seconds}, {"cells", cells}};
}

std::string CompareToMarkdown(const CompareResult& r) {
  std::string out = fmt::format("Seeds {}; J = tr E/E_rbc + (1-tr) P/P_rbc (lower is better); mean (min..max) over seeds. "
                                "The fixed set-points and the schedule each at its best start time in the cell (hours of "
                                "warm-up before occupancy, in brackets).\n",
                                fmt::join(r.seeds, ", "));
  for (const CompareCell& c : r.cells) {
    out += fmt::format("\n### {} tr={:g}: best admissible fixed {} J {}, schedule {}, oracle {}\n\n",
                       ToString(c.season), c.tradeoff, c.best_fixed.empty() ? "none" : c.best_fixed,
                       FormatFinite(c.best_fixed_j, "{:.3f}"), FormatFinite(c.schedule_j, "{:.3f}"), FormatFinite(c.oracle_j, "{:.3f}"));
    out += "| controller | J | J / best fixed | J / rule alone | first week J | energy kWh | mean abs PMV | abs PMV > 0.75 | "
           "changes/day | reversals/day | oracle share | learnt / network share |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const ControllerRow* rule = c.Find("pmv-rule");
    for (const ControllerRow& row : c.rows) {
      const bool learning = row.learnt_share.max > 0;
      out += fmt::format("| {} | {} ({}..{}) | {} | {} | {} | {} | {} | {} % | {} | {} | {} % | {} |\n", row.Label(),
                         FormatFinite(row.j.mean, "{:.3f}"), FormatFinite(row.j.min, "{:.3f}"), FormatFinite(row.j.max, "{:.3f}"),
                         FormatFinite(row.j.mean / c.best_fixed_j, "{:.3f}"),
                         FormatFinite(rule ? row.j.mean / rule->j.mean : NAN, "{:.3f}"), FormatFinite(row.first_days_j.mean, "{:.3f}"),
                         FormatFinite(row.energy_kwh.mean, "{:.1f}"), FormatFinite(row.mean_abs_pmv.mean, "{:.3f}"),
                         FormatFinite(100 * row.share_over_075.mean, "{:.1f}"), FormatFinite(row.changes_per_day.mean, "{:.1f}"),
                         FormatFinite(row.reversals_per_day.mean, "{:.1f}"), FormatFinite(100 * row.oracle_share, "{:.0f}"),
                         learning ? fmt::format("{:.0f} / {:.0f} %", 100 * row.learnt_share.mean, 100 * row.network_share.mean)
                                  : std::string("-"));
    }
    out += ChangeoverLine(c);
  }
  return out;
}

}  // namespace plugtherm::sim::experiment
