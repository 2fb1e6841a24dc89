// Experiment results as JSON and CSV, the formats `plugtherm-sim run` and `table1` write.
#pragma once

#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <string>

#include "zone_sim/experiment/season_run.h"

namespace plugtherm::sim::experiment {

nlohmann::json ToJson(const Kpis& k);
// The run's KPIs at top level, plus what produced them and the per-zone KPIs.
nlohmann::json RunToJson(const RunOptions& o, const RunResult& r);
Status WriteTrajectoryCsv(const std::string& path, const RunResult& r);
Status WriteText(const std::string& path, const std::string& text);
// Results never hold NaN or inf: the first non-finite number is an error naming its place
// (e.g. /per_zone/0/mean_abs_pmv), and nothing is written.
Status CheckFinite(const nlohmann::json& j);
// CheckFinite, then j.dump(2) and a newline to `path`.
Status WriteJson(const std::string& path, const nlohmann::json& j);
// The Markdown reports' one rule for a missing figure (NaN or inf, e.g. a ratio to a best fixed
// set-point that no set-point was admissible for): it reads "n/a", never "nan".
inline std::string FormatFinite(double v, fmt::format_string<double> spec) {
  return std::isfinite(v) ? fmt::format(spec, double{v}) : "n/a";  // a prvalue, as spec was made for
}

}  // namespace plugtherm::sim::experiment
