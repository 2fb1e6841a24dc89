// Runs gnuplot on a script already written in a folder, when gnuplot is installed. The one place
// the simulator starts another program through the shell; the libraries only write files.
#pragma once

#include <string>

namespace plugtherm::sim::cli {

// Runs `gnuplot <script>` with `dir` as the working folder, its stderr to dir/gnuplot.log.
// False when gnuplot is not on PATH or fails.
bool RunGnuplot(const std::string& dir, const std::string& script);

}  // namespace plugtherm::sim::cli
