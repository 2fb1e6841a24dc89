#include "edge_agent/outputs/setpoint_sink.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

namespace plugtherm::edge {
namespace {

constexpr const char* kPlaceholders[] = {"{setpoint}", "{mode}", "{hvac_on}", "{step}", "{source}"};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

class MqttSink final : public SetpointSink {
 public:
  MqttSink(mqtt::Client* client, std::string topic, std::string payload, bool retain)
      : client_(client), topic_(std::move(topic)), payload_(std::move(payload)), retain_(retain) {}
  Status Send(const SetpointCommand& c) override { return client_->Publish(topic_, ExpandTemplate(payload_, c), retain_); }
  std::string Describe() const override { return "mqtt " + topic_; }

 private:
  mqtt::Client* client_;
  std::string topic_, payload_;
  bool retain_;
};

class ExecSink final : public SetpointSink {
 public:
  ExecSink(std::vector<std::string> argv, double timeout_s) : argv_(std::move(argv)), timeout_s_(timeout_s) {}
  // A hook still running when the agent stops is stopped too, not waited for forever.
  ~ExecSink() override {
    if (child_ <= 0 || finished_ || waitpid(child_, nullptr, WNOHANG) == child_) return;
    kill(-child_, SIGKILL);
    waitpid(child_, nullptr, 0);
  }

  Status Send(const SetpointCommand& c) override {
    Poll();
    // A failed last run is reported, and this set-point still goes out: an Off must not wait.
    const Status last = Reap();
    if (child_ > 0) return Status::Internal(fmt::format("{}: the last run (pid {}) has not finished", Describe(), child_));
    std::vector<std::string> args;
    for (const std::string& a : argv_) args.push_back(ExpandTemplate(a, c));
    std::vector<char*> cargs;
    for (std::string& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) return Status::IoError(fmt::format("{}: fork: {}", Describe(), std::strerror(errno)));
    if (pid == 0) RunChild(cargs);
    setpgid(pid, pid);  // also here: a kill of the group must not race the child's own setpgid
    child_ = pid;
    deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                        std::chrono::duration<double>(timeout_s_));
    return last.ok() ? Status::Ok() : Status::Internal(last.message() + "; this set-point went out");
  }

  // A hung relay script would hold back every later set-point: past its timeout it is killed,
  // with whatever it started (its own process group), and the next Send reports it.
  void Poll() override {
    if (child_ <= 0 || killed_ || finished_ || std::chrono::steady_clock::now() < deadline_) return;
    if (waitpid(child_, &status_, WNOHANG) == child_) {
      finished_ = true;
      return;
    }
    kill(-child_, SIGKILL);
    killed_ = true;
  }

  std::string Describe() const override { return "exec " + argv_.front(); }

 private:
  // In the child, between fork and exec: only async-signal-safe calls.
  [[noreturn]] static void RunChild(std::vector<char*>& cargs) {
    setpgid(0, 0);
    // The agent's sockets, SQLite and lock files are not the hook's to hold open.
    if (close_range(3, ~0U, 0) != 0)
      for (int fd = 3; fd < 1024; ++fd) close(fd);
    execv(cargs[0], cargs.data());
    _exit(127);
  }

  // The previous run's outcome, once it has ended.
  Status Reap() {
    if (child_ <= 0) return Status::Ok();
    if (!finished_ && waitpid(child_, &status_, killed_ ? 0 : WNOHANG) != child_) return Status::Ok();
    const int status = status_;
    const bool killed = killed_;
    child_ = 0;
    finished_ = killed_ = false;
    if (killed)
      return Status::Internal(fmt::format("{}: the last run took longer than its timeout of {} s and was killed", Describe(), timeout_s_));
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return Status::Ok();
    return Status::Internal(fmt::format("{}: the last run failed ({})", Describe(),
                                        WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status)) : "killed by a signal"));
  }

  std::vector<std::string> argv_;
  double timeout_s_;
  pid_t child_ = 0;
  std::chrono::steady_clock::time_point deadline_;
  int status_ = 0;
  bool finished_ = false;  // reaped by Poll, its status kept for the next Send
  bool killed_ = false;
};

}  // namespace

Status CheckTemplate(const std::string& text) {
  std::string rest = text;
  for (const char* p : kPlaceholders) rest = Replace(rest, p, "");
  // JSON templates hold braces of their own: only a {word} is taken for a placeholder.
  for (size_t open = rest.find('{'); open != std::string::npos; open = rest.find('{', open + 1)) {
    const size_t close = rest.find('}', open);
    if (close == std::string::npos) break;
    const std::string inner = rest.substr(open + 1, close - open - 1);
    if (!inner.empty() && inner.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos)
      return Status::InvalidArgument(fmt::format("unknown placeholder {{{}}} (known: {{setpoint}}, {{mode}}, {{hvac_on}}, {{step}}, {{source}})", inner));
  }
  return Status::Ok();
}

std::string ExpandTemplate(const std::string& text, const SetpointCommand& c) {
  std::string out = Replace(text, "{setpoint}", fmt::format("{}", c.setpoint_c));
  out = Replace(out, "{mode}", !c.hvac_on ? "off" : c.cooling ? "cool" : "heat");
  out = Replace(out, "{hvac_on}", c.hvac_on ? "true" : "false");
  out = Replace(out, "{step}", std::to_string(c.step));
  return Replace(out, "{source}", std::to_string(c.source));
}

std::unique_ptr<SetpointSink> MakeMqttSink(mqtt::Client* client, std::string topic, std::string payload, bool retain) {
  return std::make_unique<MqttSink>(client, std::move(topic), std::move(payload), retain);
}

std::unique_ptr<SetpointSink> MakeExecSink(std::vector<std::string> argv, double timeout_s) {
  return std::make_unique<ExecSink>(std::move(argv), timeout_s);
}

}  // namespace plugtherm::edge
