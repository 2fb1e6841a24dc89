#include "zone_sim/distributed/child_process.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "core/util/console.h"

extern char** environ;

namespace plugtherm::sim::distributed {
namespace {

std::string DescribeExit(int wait_status) {
  if (WIFEXITED(wait_status)) return fmt::format("exit status {}", WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) return fmt::format("killed by signal {} ({})", WTERMSIG(wait_status), strsignal(WTERMSIG(wait_status)));
  return fmt::format("wait status {}", wait_status);
}

// The last non-empty line of the log, which for our programs says why they stopped.
std::string LastLogLine(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string tail(static_cast<size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  const size_t nl = tail.rfind('\n');
  return nl == std::string::npos ? tail : tail.substr(nl + 1);
}

}  // namespace

Status ChildProcess::Start() {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // Fast DDS opens its sockets without close-on-exec: every agent held the simulator's, so a
  // simulator killed with agents still alive left its ports bound in its host (glibc 2.34).
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
  std::vector<char*> args;
  for (auto& a : argv_) args.push_back(a.data());
  args.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    return Status::IoError(fmt::format("cannot start {} ({}): {}", name_, argv_[0], strerror(rc)));
  }
  started_at_ = Clock::now();
  return Status::Ok();
}

bool ChildProcess::Failing() const {
  if (same_failures_ == 0 || !failure_.ok()) return false;
  return pid_ <= 0 || Clock::now() - started_at_ < std::chrono::duration<double>(policy_.healthy_after_s);
}

bool ChildProcess::Reap() {
  if (pid_ <= 0) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return false;
  OnExit(r == pid_ ? status : -1);
  return true;
}

void ChildProcess::OnExit(int wait_status) {
  pid_ = -1;
  const bool quick = Clock::now() - started_at_ < std::chrono::duration<double>(policy_.healthy_after_s);
  // SIGKILL comes from outside (kill -9, a fault campaign): not a way the child fails by itself.
  const bool killed = WIFSIGNALED(wait_status) && WTERMSIG(wait_status) == SIGKILL;
  same_failures_ = killed ? 0 : quick && wait_status == last_wait_status_ ? same_failures_ + 1 : 1;
  last_wait_status_ = wait_status;
  if (same_failures_ >= policy_.max_same_failures) {
    const std::string last = LastLogLine(log_path_);
    failure_ = Status::Internal(fmt::format(
        "{} failed the same way {} times in a row ({}, each within {} s of its start); not restarting it. "
        "Its log {} ends: {}",
        name_, same_failures_, DescribeExit(wait_status), policy_.healthy_after_s, log_path_, last.empty() ? "(empty)" : last));
    return;  // Supervise's callers report it
  }
  const double backoff =
      std::min(policy_.max_backoff_s, policy_.first_backoff_s * std::pow(2.0, std::max(0, same_failures_ - 1)));
  PrintErr("co-simulation: {} exited ({}); restarting it in {} s\n", name_, DescribeExit(wait_status), backoff);
  restart_pending_ = true;
  restart_at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(backoff));
}

Status ChildProcess::Supervise() {
  Reap();
  if (!failure_.ok()) return failure_;
  if (restart_pending_ && Clock::now() >= restart_at_) {
    restart_pending_ = false;
    ++restarts_;
    if (Status s = Start(); !s.ok()) failure_ = s;
  }
  return failure_;
}

bool ChildProcess::CheckAlive(bool restart) {
  if (restart) return Supervise().ok() && pid_ > 0;
  if (pid_ > 0 && !Reap()) return true;
  return false;
}

void ChildProcess::Stop() {
  restart_pending_ = false;
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  for (int i = 0; i < 100; ++i) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

}  // namespace plugtherm::sim::distributed
