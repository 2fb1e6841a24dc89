// `plugtherm-sim compare --building F --weather F [--season S] [--seeds 1-5] [--json F]`: every
// controller side by side on one house (zone_sim/experiment/compare.h).
#pragma once

#include <CLI/CLI.hpp>

namespace plugtherm::sim::cli {
void RegisterCompareCommand(CLI::App& app);
}
