// Where plugtherm-sim finds its data files, and how its commands report errors.
#pragma once

#include <string>

#include "core/util/status.h"

namespace plugtherm::sim::cli {

// A file under zone_sim/data/: PLUGTHERM_DATA_DIR if set, else the source tree's copy.
std::string DataPath(const std::string& relative);
// The folder of the running executable (plugtherm-edge and plugtherm-trainer sit beside it).
std::string ExecutableDir();
// Prints "plugtherm-sim: <status>" to stderr and returns the exit code 2.
int Fail(const Status& s);

}  // namespace plugtherm::sim::cli
