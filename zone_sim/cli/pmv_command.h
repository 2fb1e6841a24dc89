// `plugtherm-sim pmv`: the ISO 7730 calculator for people.
#pragma once

#include <CLI/CLI.hpp>

namespace plugtherm::sim::cli {
void RegisterPmvCommand(CLI::App& app);
}
