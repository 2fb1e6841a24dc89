#include "zone_sim/cli/gnuplot.h"

#include <cstdlib>
#include <fmt/format.h>

namespace plugtherm::sim::cli {

bool RunGnuplot(const std::string& dir, const std::string& script) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return false;
  const std::string cmd = fmt::format("cd '{}' && gnuplot {} 2>gnuplot.log", dir, script);
  return std::system(cmd.c_str()) == 0;
}

}  // namespace plugtherm::sim::cli
