#include "zone_sim/cluster/slurm_runner.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#include "core/util/atomic_file.h"

namespace plugtherm::sim::cluster {
namespace {

std::string ShellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

// Runs argv to its end with stdout and stderr in `log`; its exit code, or an error if it could
// not be started or was killed.
Result<int> RunToEnd(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return Status::IoError(fmt::format("cannot start {}: {}", argv[0], std::strerror(rc)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return Status::IoError(fmt::format("waiting for {}: {}", argv[0], std::strerror(errno)));
  if (!WIFEXITED(status)) return Status::IoError(fmt::format("{} was killed by signal {}", argv[0], WTERMSIG(status)));
  return WEXITSTATUS(status);
}

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

Status WriteScript(const SlurmOptions& o, const std::string& path) {
  std::string command;
  for (const std::string& a : o.task_argv) command += ShellQuoted(a) + " ";
  std::ofstream out(path);
  out << "#!/bin/sh\n# One run of a plugtherm sweep: task $SLURM_ARRAY_TASK_ID of the array.\nexec " << command
      << "\"$SLURM_ARRAY_TASK_ID\"\n";
  out.close();
  if (!out) return Status::IoError(fmt::format("cannot write {}", path));
  std::error_code ec;
  std::filesystem::permissions(path, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
  if (ec) return Status::IoError(fmt::format("cannot make {} executable: {}", path, ec.message()));
  return Status::Ok();
}

Result<nlohmann::json> ReadResult(const std::string& dir, size_t task, const std::string& job_id) {
  std::ifstream in(ResultPath(dir, task));
  if (!in) return Status::NotFound(fmt::format("task {} wrote no result (its log: {}/task_{}.log: {})", task, dir, task,
                                               LastLine(fmt::format("{}/task_{}.log", dir, task))));
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("result"))
    return Status::Corruption(fmt::format("{}: not a task's result", ResultPath(dir, task)));
  const auto text = [&j](const char* key) { return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string(); };
  const std::string got_job = text("slurm_array_job_id"), got_task = text("slurm_array_task_id");
  if (got_job != job_id || got_task != std::to_string(task))
    return Status::Corruption(fmt::format("{}: written by job '{}' task '{}', not by task {} of job {}", ResultPath(dir, task), got_job,
                                          got_task, task, job_id));
  return j["result"];
}

// sbatch --parsable prints "<job id>[;<cluster>]" before it waits.
std::string JobIdOf(const std::string& sbatch_log) {
  std::ifstream in(sbatch_log);
  std::string line;
  while (std::getline(in, line)) {
    const std::string id = line.substr(0, line.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) return id;
  }
  return "";
}

}  // namespace

TaskIds CurrentTaskIds() { return {Env("SLURM_ARRAY_JOB_ID"), Env("SLURM_ARRAY_TASK_ID")}; }

std::string ResultPath(const std::string& dir, size_t task) { return fmt::format("{}/result_{}.json", dir, task); }

Status WriteResult(const std::string& dir, size_t task, const nlohmann::json& result) {
  const TaskIds ids = CurrentTaskIds();
  const nlohmann::json j = {{"slurm_array_job_id", ids.job}, {"slurm_array_task_id", ids.task}, {"result", result}};
  return WriteFileAtomically(ResultPath(dir, task), j.dump() + "\n");
}

Result<std::vector<nlohmann::json>> RunArray(const SlurmOptions& o, size_t count) {
  if (count == 0) return std::vector<nlohmann::json>{};
  if (o.task_argv.empty() || o.task_argv[0].empty() || o.task_argv[0][0] != '/')
    return Status::InvalidArgument("slurm: a task's command needs an absolute path");
  std::error_code ec;
  std::filesystem::create_directories(o.dir, ec);
  if (ec) return Status::IoError(fmt::format("slurm: cannot make {}: {}", o.dir, ec.message()));
  const std::string dir = std::filesystem::absolute(o.dir).string();
  for (size_t i = 0; i < count; ++i) {  // never an old sweep's
    std::filesystem::remove(ResultPath(dir, i), ec);
    if (ec) return Status::IoError(fmt::format("slurm: cannot remove {}: {}", ResultPath(dir, i), ec.message()));
  }
  const std::string script = dir + "/task.sh";
  if (Status s = WriteScript(o, script); !s.ok()) return s;
  std::vector<std::string> argv = {o.sbatch, "--wait", "--parsable", fmt::format("--array=0-{}", count - 1),
                                   "--job-name=plugtherm-sweep", "--ntasks=1", "--cpus-per-task=1",
                                   fmt::format("--output={}/task_%a.log", dir),
                                   "--chdir=" + std::filesystem::current_path().string()};
  if (!o.partition.empty()) argv.push_back("--partition=" + o.partition);
  argv.push_back(script);
  const std::string log = dir + "/sbatch.log";
  auto rc = RunToEnd(argv, log);
  if (!rc.ok()) return rc.status();
  const std::string job_id = JobIdOf(log);
  if (job_id.empty()) return Status::IoError(fmt::format("slurm: sbatch submitted nothing (exit {}): {}", *rc, LastLine(log)));
  std::vector<nlohmann::json> results;
  std::string missing;
  for (size_t i = 0; i < count; ++i) {
    auto r = ReadResult(dir, i, job_id);
    if (r.ok()) results.push_back(std::move(r).value());
    else if (missing.empty()) missing = r.status().message();
  }
  if (!missing.empty())
    return Status::IoError(fmt::format("slurm: job {} (sbatch exit {}): {} of {} tasks without a result; first: {}", job_id, *rc,
                                       count - results.size(), count, missing));
  return results;
}

}  // namespace plugtherm::sim::cluster
