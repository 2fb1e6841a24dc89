// `compare --slurm DIR`: the comparison's runs as one Slurm job array in DIR, the report made here
// from what the tasks wrote; each task is this same command line with `--slurm-task I` added,
// which runs the plan's run I alone (experiment::RunCompareJob) and writes its summary.
#pragma once

#include <optional>
#include <string>

#include "zone_sim/experiment/compare.h"

namespace plugtherm::sim::cli {

struct SlurmArgs {
  std::string dir;
  std::optional<size_t> task;  // set in an array's task
  std::string partition;
};

// Hands o's runs to Slurm (sets o.run_jobs); the tasks repeat this process's command line.
Status RunOnSlurm(experiment::CompareOptions& o, const SlurmArgs& a);
// An array's task: runs o's run *a.task and writes its result; the command's exit code.
int RunSlurmTask(const experiment::CompareOptions& o, const SlurmArgs& a);

}  // namespace plugtherm::sim::cli
