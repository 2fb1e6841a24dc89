#include "edge_agent/changeover_store.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace plugtherm::edge {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("changeover_store_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(ChangeoverStore, ReadsBackWhatItSaved) {
  const std::string path = TempPath("saved.json");
  control::ChangeoverEvidence e;
  e.cooling = true;
  e.far_s = 1.0 / 3.0;
  e.current_s = 7200.5;
  e.changes = 3;
  e.last_time = 1700000400;
  e.changed_at = 1700000000;
  ASSERT_TRUE(SaveChangeoverEvidence(path, e).ok());
  auto back = LoadChangeoverEvidence(path);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  ASSERT_TRUE(back->has_value());
  const control::ChangeoverEvidence& b = **back;
  EXPECT_TRUE(b.cooling);
  EXPECT_EQ(b.far_s, e.far_s);
  EXPECT_EQ(b.current_s, e.current_s);
  EXPECT_EQ(b.changes, 3);
  EXPECT_EQ(b.last_time, e.last_time);
  EXPECT_EQ(b.changed_at, e.changed_at);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(ChangeoverStore, NoFileIsNoEvidence) {
  auto back = LoadChangeoverEvidence(TempPath("never_written.json"));
  ASSERT_TRUE(back.ok());
  EXPECT_FALSE(back->has_value());
}

TEST(ChangeoverStore, RefusesAFileThatBreaksARuleByName) {
  const std::string path = TempPath("bad.json");
  const std::pair<const char*, const char*> cases[] = {
      {"{\"side\":\"both\",\"far_s\":0,\"current_s\":0,\"changes\":0}", "side"},
      {"{\"side\":\"heat\",\"far_s\":-5,\"current_s\":0,\"changes\":0}", "far_s"},
      {"{\"side\":\"heat\",\"far_s\":0,\"current_s\":\"x\",\"changes\":0}", "current_s"},
      {"{\"side\":\"heat\",\"far_s\":0,\"current_s\":0,\"changes\":1.5}", "changes"},
      {"{\"side\":\"heat\",\"far_s\":0,\"current_s\":0,\"changes\":0,\"last_time\":10,\"changed_at\":20}", "changed_at"},
      {"{\"side\":\"heat\",\"far_s\":0,\"current_s\":0,\"changes\":0,\"last_time\":0.5}", "last_time"},
      {"not json", "not a JSON object"},
  };
  for (const auto& [text, field] : cases) {
    WriteFile(path, text);
    auto back = LoadChangeoverEvidence(path);
    ASSERT_FALSE(back.ok()) << text;
    EXPECT_NE(back.status().message().find(field), std::string::npos) << back.status().message();
    EXPECT_NE(back.status().message().find(path), std::string::npos) << back.status().message();
  }
}

}  // namespace
}  // namespace plugtherm::edge
