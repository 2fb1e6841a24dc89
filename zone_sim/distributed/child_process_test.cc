#include "zone_sim/distributed/child_process.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <gtest/gtest.h>
#include <thread>
#include <unistd.h>

namespace plugtherm::sim::distributed {
namespace {

// Supervises `child` until it is given up or `limit` passes; the last Supervise status.
Status SuperviseFor(ChildProcess& child, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  Status s;
  while (std::chrono::steady_clock::now() < deadline) {
    s = child.Supervise();
    if (!s.ok()) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return s;
}

std::string LogPath(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("plugtherm_child_") + name + std::to_string(getpid()) + ".log")).string();
}

TEST(ChildProcess, InheritsNoDescriptorButItsOutput) {
  const std::string log = LogPath("fds");
  const int held = dup(STDOUT_FILENO);  // as a socket without close-on-exec would be
  ASSERT_GE(held, 3);
  ChildProcess child("lister", {"/bin/sh", "-c", "ls /proc/$$/fd"}, log, {1, 0.01, 0.05, 10});
  ASSERT_TRUE(child.Start().ok());
  while (child.CheckAlive(false)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  close(held);
  std::ifstream in(log);
  std::vector<std::string> fds;
  for (std::string fd; in >> fd;) fds.push_back(fd);
  EXPECT_EQ(fds, (std::vector<std::string>{"0", "1", "2"})) << "open in the child: " << ::testing::PrintToString(fds);
  std::filesystem::remove(log);
}

TEST(ChildProcess, SameQuickFailureIsGivenUpWithItsReason) {
  const std::string log = LogPath("same");
  ChildProcess child("failing child", {"/bin/sh", "-c", "echo 'cannot open the book'; exit 3"}, log, {3, 0.01, 0.05, 10});
  ASSERT_TRUE(child.Start().ok());
  const Status s = SuperviseFor(child, std::chrono::seconds(10));
  ASSERT_FALSE(s.ok()) << "a child failing the same way was restarted for 10 s";
  EXPECT_EQ(child.restarts(), 2);
  EXPECT_NE(s.message().find("failing child failed the same way 3 times"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("exit status 3"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("cannot open the book"), std::string::npos) << s.message();
  EXPECT_FALSE(child.Supervise().ok());  // and stays given up
  EXPECT_EQ(child.restarts(), 2);
  std::filesystem::remove(log);
}

// Supervises a child running `script` for 0.6 s: it must be restarted more than 3 times.
void ExpectAlwaysRestarted(const char* name, const char* script, RestartPolicy policy) {
  const std::string log = LogPath(name);
  ChildProcess child(name, {"/bin/sh", "-c", script}, log, policy);
  ASSERT_TRUE(child.Start().ok());
  EXPECT_TRUE(SuperviseFor(child, std::chrono::milliseconds(600)).ok());
  EXPECT_GT(child.restarts(), 3);
  child.Stop();
  std::filesystem::remove(log);
}

// A child that ran past healthy_after_s before it died is not failing at start: it is
// restarted every time.
TEST(ChildProcess, FailuresAfterAHealthyRunAreRestarted) { ExpectAlwaysRestarted("healthy", "exit 3", {3, 0.01, 0.05, 0}); }

// SIGKILL comes from outside (kill -9, a crash campaign): restarted every time, however quick.
TEST(ChildProcess, AChildKilledFromOutsideIsAlwaysRestarted) {
  ExpectAlwaysRestarted("killed", "kill -9 $$", {3, 0.01, 0.05, 10});
}

TEST(ChildProcess, RestartWaitsItsBackoff) {
  const std::string log = LogPath("backoff");
  ChildProcess child("slow child", {"/bin/sh", "-c", "exit 1"}, log, {5, 0.4, 1, 10});
  ASSERT_TRUE(child.Start().ok());
  EXPECT_TRUE(SuperviseFor(child, std::chrono::milliseconds(200)).ok());
  EXPECT_EQ(child.restarts(), 0);  // exited at once, but its restart is 0.4 s away
  EXPECT_TRUE(SuperviseFor(child, std::chrono::milliseconds(400)).ok());
  EXPECT_EQ(child.restarts(), 1);
  child.Stop();
  std::filesystem::remove(log);
}

}  // namespace
}  // namespace plugtherm::sim::distributed
