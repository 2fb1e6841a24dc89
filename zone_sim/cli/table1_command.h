// `plugtherm-sim table1 --building FILE --weather FILE --out DIR`: the paper's Table 1.
#pragma once

#include <CLI/CLI.hpp>

namespace plugtherm::sim::cli {
void RegisterTable1Command(CLI::App& app);
}
