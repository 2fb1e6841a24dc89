// The Table 1 report, from the runs of table1.h: table1.json (every number, the paper's beside
// ours, the seed recorded), table1.md (the same as tables), the data files of figures 3-5 and
// the gnuplot script that draws them. Writes files only; running gnuplot is the caller's.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "zone_sim/experiment/table1.h"

namespace plugtherm::sim::experiment {

inline constexpr const char* kTable1JsonFile = "table1.json";
inline constexpr const char* kTable1MarkdownFile = "table1.md";
inline constexpr const char* kTable1GnuplotFile = "figures.gp";

nlohmann::json Table1ToJson(const Table1Options& options, const std::vector<Table1Run>& runs);
// wall_s: the seconds the whole command took, quoted in the text.
std::string Table1ToMarkdown(const Table1Options& options, const std::vector<Table1Run>& runs, double wall_s);

// fig3_day.dat, fig4_td.dat and fig5_energy_comfort.dat in `dir`; per_day: trajectory points a day.
Status WriteTable1FigureData(const std::string& dir, const std::vector<Table1Run>& runs, size_t per_day);

// The gnuplot script reading the figure data in its working folder, and the PNGs it writes there.
std::string_view Table1GnuplotScript();
std::vector<std::string> Table1PlotFiles();

}  // namespace plugtherm::sim::experiment
