// `plugtherm-sim run`: one season of one controller on one building, KPIs as JSON.
#pragma once

#include <CLI/CLI.hpp>

namespace plugtherm::sim::cli {
void RegisterRunCommand(CLI::App& app);
}
