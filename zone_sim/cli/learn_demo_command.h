// `plugtherm-sim learn-demo`: the learning controller against fixed set-points on the toy zone.
#pragma once

#include <CLI/CLI.hpp>

namespace plugtherm::sim::cli {
void RegisterLearnDemoCommand(CLI::App& app);
}
