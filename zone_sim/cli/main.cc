// plugtherm-sim: the zone simulator and its tools.
#include <CLI/CLI.hpp>

#include "zone_sim/cli/bestest_command.h"
#include "zone_sim/cli/compare_command.h"
#include "zone_sim/cli/learn_demo_command.h"
#include "zone_sim/cli/pmv_command.h"
#include "zone_sim/cli/run_command.h"
#include "zone_sim/cli/table1_command.h"
#include "core/util/console.h"
#include "plugtherm/version.h"

int main(int argc, char** argv) {
  CLI::App app{"plugtherm-sim: zone simulator, experiments and comfort tools"};
  app.set_version_flag("--version", "plugtherm-sim " PLUGTHERM_VERSION);
  app.require_subcommand(1);
  plugtherm::sim::cli::RegisterPmvCommand(app);
  plugtherm::sim::cli::RegisterLearnDemoCommand(app);
  plugtherm::sim::cli::RegisterBestestCommand(app);
  plugtherm::sim::cli::RegisterRunCommand(app);
  plugtherm::sim::cli::RegisterTable1Command(app);
  plugtherm::sim::cli::RegisterCompareCommand(app);
  return plugtherm::RunWithCheckedOutput("plugtherm-sim", [&] {
    CLI11_PARSE(app, argc, argv);
    return 0;
  });
}
