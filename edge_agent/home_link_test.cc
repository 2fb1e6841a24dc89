#include "edge_agent/home_link.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace plugtherm::edge {
namespace {

// A broker password in a file anyone on the machine can read is refused before any connection.
TEST(HomeLink, APasswordFileOthersCanReadIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_pw_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "mqtt.password";
  std::ofstream(file) << "secret\n";
  AgentConfig c;
  c.zone_id = "z";
  c.state_dir = dir.string();
  c.home.mqtt.url = "mqtt://127.0.0.1:1";
  c.home.mqtt.password_file = file.string();
  std::filesystem::permissions(file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                                         std::filesystem::perms::group_read | std::filesystem::perms::others_read);
  auto link = HomeLink::Create(c, [](const std::string&) {});
  ASSERT_FALSE(link.ok());
  EXPECT_NE(link.status().message().find("mode 0644 lets others read it"), std::string::npos) << link.status().message();
  std::filesystem::permissions(file, std::filesystem::perms::owner_read | std::filesystem::perms::group_read);
  EXPECT_TRUE(HomeLink::Create(c, [](const std::string&) {}).ok());  // 0440: the agent's group may read it
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plugtherm::edge
