// `--slurm DIR` of compare and table1: a command's runs as one Slurm job array in DIR, the report
// made here from what the tasks wrote. Each task is this same command line with `--slurm-task I`
// added, which makes the plan's run I alone and writes its result (cluster/slurm_runner.h).
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/util/status.h"
#include "zone_sim/cluster/slurm_runner.h"

namespace plugtherm::sim::cli {

struct SlurmArgs {
  std::string dir;
  std::optional<size_t> task;  // set in an array's task
  std::string partition;
};

// --slurm, --slurm-partition and the array's own --slurm-task (hidden), on `cmd`; `what` names
// the command's runs in the help ("the runs", "the table's runs").
void AddSlurmOptions(CLI::App& cmd, SlurmArgs& args, const std::string& what);

// The array whose tasks repeat this process's command line, its program as an absolute path.
Result<cluster::SlurmOptions> ArrayOfThisCommand(const SlurmArgs& a);

// Runs tasks 0..runs-1 of `slurm` and reads each task's result with `from_json`, in task order;
// an error names the result file it could not read.
template <typename T>
Result<std::vector<T>> RunTasks(const cluster::SlurmOptions& slurm, size_t runs,
                                Result<T> (*from_json)(const nlohmann::json&)) {
  auto results = cluster::RunArray(slurm, runs);
  if (!results.ok()) return results.status();
  std::vector<T> out;
  out.reserve(results->size());
  for (size_t i = 0; i < results->size(); ++i) {
    auto r = from_json((*results)[i]);
    if (!r.ok()) return Status::Corruption(fmt::format("{}: {}", cluster::ResultPath(slurm.dir, i), r.status().message()));
    out.push_back(std::move(r).value());
  }
  return out;
}

// An array's task: writes its run's result (or reports its error); the command's exit code.
int WriteTaskResult(const SlurmArgs& a, const Result<nlohmann::json>& result);

}  // namespace plugtherm::sim::cli
