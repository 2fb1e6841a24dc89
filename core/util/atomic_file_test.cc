#include "core/util/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <unistd.h>

namespace plugtherm {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("atomic_file_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "state.json").string();
  ASSERT_TRUE(WriteFileAtomically(path, "first\n").ok());
  ASSERT_TRUE(WriteFileAtomically(path, "second\n").ok());
  EXPECT_EQ(ReadAll(path), "second\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AFolderThatIsNotThereIsAnErrorNamingTheFile) {
  const std::string path = "/nonexistent-plugtherm-folder/state.json";
  const Status s = WriteFileAtomically(path, "x");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent-plugtherm-folder/state.json"), std::string::npos) << s.message();
}

// A rename over a folder fails after the temporary was written: the temporary goes, the folder stays.
TEST(AtomicFile, AFailedRenameLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("atomic_file_dir_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "occupied" / "child");
  const std::string path = (dir / "occupied").string();
  EXPECT_FALSE(WriteFileAtomically(path, "x").ok());
  EXPECT_TRUE(std::filesystem::is_directory(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plugtherm
