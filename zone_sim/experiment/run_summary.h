// What a comparison takes from one run: its KPIs, its first days and its set-point moves. A run
// made elsewhere (a cluster's task, zone_sim/cluster/) hands it back as JSON, and the report
// made from it equals the one made in-process to the last digit: every number is written in the
// shortest form that reads back as the same double.
#pragma once

#include <nlohmann/json.hpp>

#include "zone_sim/experiment/objective.h"
#include "zone_sim/experiment/season_run.h"

namespace plugtherm::sim::experiment {

struct RunSummary {
  Kpis total;
  Window first_days;
  SetpointMoves moves;
  double wall_seconds = 0;
};

// `first_days`: the window's length (CompareOptions::first_days); needs the run's trajectory.
RunSummary Summarise(const RunResult& r, int first_days);

nlohmann::json SummaryToJson(const RunSummary& s);
// Corruption naming the missing or mistyped field.
Result<RunSummary> SummaryFromJson(const nlohmann::json& j);

}  // namespace plugtherm::sim::experiment
