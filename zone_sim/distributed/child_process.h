// A child process of the co-simulation (trainer or edge agent): started with posix_spawn, its
// output in a log file, watched, restarted when it dies, stopped with SIGTERM (then SIGKILL).
//
// Restarts are bounded: each waits a backoff (first_backoff_s, doubling up to max_backoff_s). A
// child that exits the same way (the same wait status) max_same_failures times in a row, each
// time within healthy_after_s of its start, is given up: it is not started again, and Supervise
// returns an error that names it, how it exited, and the last line of its log. A child killed
// with SIGKILL was stopped from outside (kill -9, a fault campaign) and is always restarted.
#pragma once

#include <chrono>
#include <string>
#include <sys/types.h>
#include <vector>

#include "core/util/status.h"

namespace plugtherm::sim::distributed {

struct RestartPolicy {
  int max_same_failures = 3;
  double first_backoff_s = 0.5;
  double max_backoff_s = 8;
  double healthy_after_s = 10;
};

class ChildProcess {
 public:
  ChildProcess(std::string name, std::vector<std::string> argv, std::string log_path, RestartPolicy policy = {})
      : name_(std::move(name)), argv_(std::move(argv)), log_path_(std::move(log_path)), policy_(policy) {}
  ~ChildProcess() { Stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  Status Start();
  // Reaps the child if it has exited and restarts it once its backoff is over. Ok while the
  // child runs or waits for its restart; the error once it is given up (and from then on).
  Status Supervise();
  // True while the process runs; when it has exited, reaps it and, if `restart`, supervises it.
  bool CheckAlive(bool restart);
  void Stop();
  // True after an exit of its own until a restart has run for healthy_after_s: a run that ends
  // meanwhile must wait for the verdict rather than report success over a failing child.
  bool Failing() const;
  int restarts() const { return restarts_; }
  pid_t pid() const { return pid_; }
  const std::string& name() const { return name_; }

 private:
  using Clock = std::chrono::steady_clock;
  bool Reap();
  void OnExit(int wait_status);

  std::string name_;
  std::vector<std::string> argv_;
  std::string log_path_;
  RestartPolicy policy_;
  pid_t pid_ = -1;
  int restarts_ = 0;
  Clock::time_point started_at_;
  bool restart_pending_ = false;
  Clock::time_point restart_at_;
  int last_wait_status_ = -1;
  int same_failures_ = 0;
  Status failure_;
};

}  // namespace plugtherm::sim::distributed
