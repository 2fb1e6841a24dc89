#include "zone_sim/experiment/table1_record.h"

#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "zone_sim/experiment/run_summary.h"

namespace plugtherm::sim::experiment {
namespace {

// The trajectory's columns the report reads, named once for both directions.
template <typename F>
void ForEachColumn(F&& f) {
  f("outdoor_c", &TrajectoryPoint::outdoor_c);
  f("air_c", &TrajectoryPoint::air_c);
  f("pmv", &TrajectoryPoint::pmv);
}

// The array `name` of j. null is NaN where `null_is_nan` (a trajectory's PMV outside ISO 7730's
// ranges is NaN, which JSON writes as null), else refused.
Result<std::vector<double>> Numbers(const nlohmann::json& j, const std::string& name, bool null_is_nan) {
  const auto it = j.find(name);
  if (it == j.end() || !it->is_array()) return Status::Corruption(fmt::format("table1 record: '{}' missing or not an array", name));
  std::vector<double> out;
  out.reserve(it->size());
  for (const auto& v : *it) {
    if (v.is_null() && null_is_nan) {
      out.push_back(NAN);
      continue;
    }
    if (!v.is_number()) return Status::Corruption(fmt::format("table1 record: '{}' holds '{}', not a number", name, v.dump()));
    out.push_back(v.get<double>());
  }
  return out;
}

Status ReadTrajectory(const nlohmann::json& j, RunResult& r) {
  const auto it = j.find("trajectory");
  if (it == j.end() || !it->is_object()) return Status::Corruption("table1 record: 'trajectory' missing or not an object");
  Status status = Status::Ok();
  bool first = true;
  ForEachColumn([&](const char* name, double TrajectoryPoint::*field) {
    if (!status.ok()) return;
    auto column = Numbers(*it, name, field == &TrajectoryPoint::pmv);
    if (!column.ok()) { status = column.status(); return; }
    if (first) r.trajectory.resize(column->size());
    first = false;
    if (column->size() != r.trajectory.size()) {
      status = Status::Corruption(fmt::format("table1 record: trajectory column '{}' has {} points, not {}", name,
                                              column->size(), r.trajectory.size()));
      return;
    }
    for (size_t i = 0; i < column->size(); ++i) r.trajectory[i].*field = (*column)[i];
  });
  return status;
}

}  // namespace

nlohmann::json Table1RecordToJson(const RunResult& r) {
  nlohmann::json j;
  j["summary"] = SummaryToJson(Summarise(r, 0));
  j["daily_msatd"] = r.daily_msatd;
  nlohmann::json& trajectory = j["trajectory"];
  ForEachColumn([&](const char* name, double TrajectoryPoint::*field) {
    nlohmann::json column = nlohmann::json::array();
    for (const TrajectoryPoint& p : r.trajectory)
      column.push_back(std::isfinite(p.*field) ? nlohmann::json(p.*field) : nlohmann::json(nullptr));
    trajectory[name] = std::move(column);
  });
  return j;
}

Result<RunResult> Table1RecordFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("summary")) return Status::Corruption("table1 record: not a JSON object with a 'summary'");
  auto summary = SummaryFromJson(j["summary"]);
  if (!summary.ok()) return summary.status();
  RunResult r;
  r.total = summary->total;
  r.wall_seconds = summary->wall_seconds;
  auto msatd = Numbers(j, "daily_msatd", false);
  if (!msatd.ok()) return msatd.status();
  r.daily_msatd = std::move(msatd).value();
  if (Status s = ReadTrajectory(j, r); !s.ok()) return s;
  return r;
}

}  // namespace plugtherm::sim::experiment
