#include "zone_sim/cli/data_paths.h"
#include "core/util/console.h"

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>

namespace plugtherm::sim::cli {

std::string DataPath(const std::string& relative) {
  const char* dir = std::getenv("PLUGTHERM_DATA_DIR");
  return std::string(dir ? dir : PLUGTHERM_SOURCE_DATA_DIR) + "/" + relative;
}

std::string ExecutableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

int Fail(const Status& s) {
  PrintErr("plugtherm-sim: {}\n", s.ToString());
  return 2;
}

}  // namespace plugtherm::sim::cli
