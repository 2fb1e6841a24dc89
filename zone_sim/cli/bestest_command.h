// `plugtherm-sim bestest --case {600,900,600ff,900ff} --weather FILE [--building FILE] --json`
#pragma once

#include <CLI/CLI.hpp>

namespace plugtherm::sim::cli {
void RegisterBestestCommand(CLI::App& app);
}
