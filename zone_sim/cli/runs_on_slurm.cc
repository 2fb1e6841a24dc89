#include "zone_sim/cli/runs_on_slurm.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/util/cli_values.h"
#include "zone_sim/cli/data_paths.h"

namespace plugtherm::sim::cli {

void AddSlurmOptions(CLI::App& cmd, SlurmArgs& args, const std::string& what) {
  CLI::Option* slurm =
      cmd.add_option("--slurm", args.dir, fmt::format("hand {} to Slurm as one job array (sbatch), sharing this folder; the same report", what))
          ->check(plugtherm::cli::kNonEmpty);
  cmd.add_option("--slurm-partition", args.partition, "the partition to submit to (default: the cluster's)")->needs(slurm);
  // The array's task: the same command line and its number (set by the job's script).
  cmd.add_option("--slurm-task", args.task, "")->needs(slurm)->check(CLI::Range(0, 1000000))->group("");
}

Result<cluster::SlurmOptions> ArrayOfThisCommand(const SlurmArgs& a) {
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
  if (argv.empty() || ec) return Status::IoError("--slurm: cannot read this process's command line");
  argv[0] = self.string();
  argv.push_back("--slurm-task");
  cluster::SlurmOptions slurm;
  slurm.dir = a.dir;
  slurm.task_argv = std::move(argv);
  slurm.partition = a.partition;
  return slurm;
}

int WriteTaskResult(const SlurmArgs& a, const Result<nlohmann::json>& result) {
  if (!result.ok()) return Fail(result.status());
  if (Status s = cluster::WriteResult(a.dir, *a.task, *result); !s.ok()) return Fail(s);
  return 0;
}

}  // namespace plugtherm::sim::cli
