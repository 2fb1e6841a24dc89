#include "edge_agent/outputs/setpoint_sink.h"

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <thread>
#include <unistd.h>

namespace plugtherm::edge {
namespace {

TEST(SetpointSink, TemplatesExpandAndUnknownPlaceholdersAreRefused) {
  EXPECT_EQ(ExpandTemplate(R"({"current_heating_setpoint": {setpoint}, "system_mode": "{mode}"})", {21.26, true}),
            R"({"current_heating_setpoint": 21.26, "system_mode": "heat"})");
  EXPECT_EQ(ExpandTemplate("{setpoint}/{mode}/{hvac_on}/{step}/{source}", {23, false, 17, 4}), "23/off/false/17/4");
  EXPECT_EQ(ExpandTemplate("{mode}", {25, true, 0, 0, true}), "cool");
  EXPECT_EQ(ExpandTemplate("{mode}", {25, false, 0, 0, true}), "off");
  EXPECT_TRUE(CheckTemplate(R"({"temperature": {setpoint}})").ok());
  Status s = CheckTemplate(R"({"temperature": {setpoint_c}})");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("{setpoint_c}"), std::string::npos);
}

// The hook gets the set-point as one argument of its own: a payload is never a shell command.
TEST(SetpointSink, ExecHookRunsWithoutAShell) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_exec_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "args").string();
  auto sink = MakeExecSink({"/usr/bin/touch", out + "-{setpoint}-{mode}", out + ";rm -rf x"});
  ASSERT_TRUE(sink->Send({22.5, true}).ok());
  for (int i = 0; i < 100 && !std::filesystem::exists(out + "-22.5-heat"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(std::filesystem::exists(out + "-22.5-heat"));
  for (int i = 0; i < 100 && !std::filesystem::exists(out + ";rm -rf x"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(std::filesystem::exists(out + ";rm -rf x"));  // one odd file name, nothing run
  std::filesystem::remove_all(dir);
}

TEST(SetpointSink, AFailedRunIsReportedAtTheNextSend) {
  auto sink = MakeExecSink({"/bin/false"});
  ASSERT_TRUE(sink->Send({21, true}).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Status s = sink->Send({21, true});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("exit 1"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("this set-point went out"), std::string::npos) << s.message();
}

// Whether `pid` runs: a zombie (killed, not yet reaped by whoever adopted it) does not.
bool Running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const size_t close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

// A hook that hangs is killed at its timeout by the loop's Poll, with what it started, and the
// next Send says so and runs again: one hung relay script does not block every later set-point.
TEST(SetpointSink, AHungHookIsKilledAtItsTimeout) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_hang_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string script = (dir / "hang.sh").string();
  std::ofstream(script) << "#!/bin/sh\nsleep 300 &\necho $! > " << (dir / "grandchild").string() << "\nwait\n";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  auto sink = MakeExecSink({script}, 1);
  ASSERT_TRUE(sink->Send({21, true}).ok());
  Status busy = sink->Send({21, true});
  EXPECT_NE(busy.message().find("has not finished"), std::string::npos) << busy.message();
  std::this_thread::sleep_for(std::chrono::milliseconds(1300));
  sink->Poll();
  Status s = sink->Send({21, true});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("longer than its timeout of 1 s"), std::string::npos) << s.message();
  pid_t grandchild = 0;
  std::ifstream(dir / "grandchild") >> grandchild;
  ASSERT_GT(grandchild, 0);
  bool gone = false;
  for (int i = 0; i < 100 && !gone; ++i) {
    gone = !Running(grandchild);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(gone) << "the hook's own child outlived the timeout";
  EXPECT_NE(s.message().find("this set-point went out"), std::string::npos) << "the kill must not cost the next command";
  std::filesystem::remove_all(dir);
}

// A run that finished before its deadline is not taken for a hung one when the loop polls after
// the deadline, however often.
TEST(SetpointSink, AFinishedRunIsNotKilledLater) {
  auto sink = MakeExecSink({"/bin/true"}, 1);
  ASSERT_TRUE(sink->Send({21, true}).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  for (int i = 0; i < 3; ++i) sink->Poll();
  EXPECT_TRUE(sink->Send({21, true}).ok());
}

// The hook sees stdin, stdout and stderr, none of the agent's sockets or files.
TEST(SetpointSink, AHookInheritsNoDescriptors) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_fds_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const int held = open((dir / "held").c_str(), O_CREAT | O_WRONLY, 0600);  // not O_CLOEXEC
  ASSERT_GE(held, 3);
  const std::string script = (dir / "fds.sh").string();
  std::ofstream(script) << "#!/bin/sh\nls /proc/$$/fd > " << (dir / "fds").string() << ".tmp\nmv "
                        << (dir / "fds").string() << ".tmp " << (dir / "fds").string() << "\n";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  auto sink = MakeExecSink({script});
  ASSERT_TRUE(sink->Send({21, true}).ok());
  for (int i = 0; i < 200 && !std::filesystem::exists(dir / "fds"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::ifstream in(dir / "fds");
  std::set<int> fds;
  for (int fd; in >> fd;) fds.insert(fd);
  close(held);
  EXPECT_FALSE(fds.count(held)) << "the hook inherited the agent's descriptor " << held;
  EXPECT_TRUE(fds.count(0) && fds.count(1) && fds.count(2));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plugtherm::edge
