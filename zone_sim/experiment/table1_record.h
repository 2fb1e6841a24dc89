// What the Table 1 report reads of one run, as JSON for a run made elsewhere (a cluster's task,
// zone_sim/cluster/): its KPIs (run_summary.h), zone 0's daily TD error and, of its trajectory,
// the outdoor air, room air and PMV that figure 3 draws (a PMV outside ISO 7730's ranges, NaN
// in the run, is null). A report made from records read back
// equals the one made in-process to the last digit: every number is written in the shortest
// form that reads back as the same double.
#pragma once

#include <nlohmann/json.hpp>

#include "core/util/status.h"
#include "zone_sim/experiment/season_run.h"

namespace plugtherm::sim::experiment {

nlohmann::json Table1RecordToJson(const RunResult& r);
// A RunResult holding what the record carries (the rest left at its defaults); Corruption
// naming the missing or mistyped field, or a trajectory whose columns differ in length.
Result<RunResult> Table1RecordFromJson(const nlohmann::json& j);

}  // namespace plugtherm::sim::experiment
