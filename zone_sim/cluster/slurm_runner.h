// Runs numbered tasks as one Slurm job array (Debian slurm-wlm: sbatch) and gathers what each
// wrote, as a research cluster runs a sweep: one array task per run, all in a shared folder.
//
// Task i runs `task_argv` with i appended as its last argument, in the submitting process's
// working directory, and must write its result to ResultPath(dir, i) (WriteResult: whole or not
// at all) with its Slurm array ids (TaskIds), which Gather checks, so a result that did not come
// from this array's task i is refused instead of taken.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/util/status.h"

namespace plugtherm::sim::cluster {

struct SlurmOptions {
  std::string dir;                     // the shared folder: the script, each task's log and result
  std::vector<std::string> task_argv;  // argv[0] an absolute path
  std::string partition;               // empty: the cluster's default
  std::string sbatch = "sbatch";
};

// The ids Slurm gives a task (SLURM_ARRAY_JOB_ID, SLURM_ARRAY_TASK_ID); empty outside one.
struct TaskIds {
  std::string job, task;
};
TaskIds CurrentTaskIds();

std::string ResultPath(const std::string& dir, size_t task);
// Writes {"slurm_array_job_id", "slurm_array_task_id", "result": result} to a temporary file and
// renames it over ResultPath(dir, task).
Status WriteResult(const std::string& dir, size_t task, const nlohmann::json& result);

// Submits tasks 0..count-1 with `sbatch --wait`, waits for the whole array, and returns each
// task's "result" in task order; an error names the tasks without a result and their logs
// (dir/task_<i>.log), or sbatch's own message (dir/sbatch.log).
Result<std::vector<nlohmann::json>> RunArray(const SlurmOptions& options, size_t count);

}  // namespace plugtherm::sim::cluster
