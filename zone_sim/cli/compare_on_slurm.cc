#include "zone_sim/cli/compare_on_slurm.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <vector>

#include "zone_sim/cli/data_paths.h"
#include "zone_sim/cluster/slurm_runner.h"
#include "zone_sim/experiment/run_summary.h"

namespace plugtherm::sim::cli {
namespace {

// This process's command line, its program as an absolute path: what each task runs again.
Result<std::vector<std::string>> OwnCommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> argv;
  for (size_t from = 0; from < all.size();) {
    const size_t end = all.find('\0', from);
    argv.push_back(all.substr(from, end - from));
    from = end == std::string::npos ? all.size() : end + 1;
  }
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (argv.empty() || ec) return Status::IoError("compare --slurm: cannot read this process's command line");
  argv[0] = self.string();
  return argv;
}

}  // namespace

Status RunOnSlurm(experiment::CompareOptions& o, const SlurmArgs& a) {
  auto argv = OwnCommandLine();
  if (!argv.ok()) return argv.status();
  cluster::SlurmOptions slurm;
  slurm.dir = a.dir;
  slurm.task_argv = std::move(argv).value();
  slurm.task_argv.push_back("--slurm-task");
  slurm.partition = a.partition;
  o.run_jobs = [slurm](size_t runs) -> Result<std::vector<experiment::RunSummary>> {
    auto results = cluster::RunArray(slurm, runs);
    if (!results.ok()) return results.status();
    std::vector<experiment::RunSummary> summaries;
    for (size_t i = 0; i < results->size(); ++i) {
      auto s = experiment::SummaryFromJson((*results)[i]);
      if (!s.ok()) return Status::Corruption(fmt::format("{}: {}", cluster::ResultPath(slurm.dir, i), s.status().message()));
      summaries.push_back(*s);
    }
    return summaries;
  };
  return Status::Ok();
}

int RunSlurmTask(const experiment::CompareOptions& o, const SlurmArgs& a) {
  auto summary = experiment::RunCompareJob(o, *a.task);
  if (!summary.ok()) return Fail(summary.status());
  if (Status s = cluster::WriteResult(a.dir, *a.task, experiment::SummaryToJson(*summary)); !s.ok()) return Fail(s);
  return 0;
}

}  // namespace plugtherm::sim::cli
