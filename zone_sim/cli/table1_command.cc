#include "zone_sim/cli/table1_command.h"

#include <fmt/format.h>
#include <memory>

#include "core/util/cli_values.h"
#include "zone_sim/cli/data_paths.h"
#include "zone_sim/cli/scenario_inputs.h"
#include "zone_sim/experiment/table1.h"
#include "core/util/console.h"

namespace plugtherm::sim::cli {
namespace {

struct Table1Args {
  ScenarioArgs scenario;
  std::string out;
  uint64_t seed = 1;
  int days = 0;
  int threads = 2;
};

int RunTable1Command(const Table1Args& a) {
  auto inputs = LoadScenario(a.scenario);
  if (!inputs.ok()) return Fail(inputs.status());
  experiment::Table1Options o;
  o.building = &inputs->building;
  o.weather = &inputs->weather;
  o.out_dir = a.out;
  o.seed = a.seed;
  auto paper = inputs->Controller(control::ControllerVariant::kNfqPaper);
  if (!paper.ok()) return Fail(paper.status());
  o.paper = *paper;
  auto nfq = inputs->Controller(control::ControllerVariant::kNfq);
  if (!nfq.ok()) return Fail(nfq.status());
  o.nfq = *nfq;
  o.days = a.days;
  o.threads = a.threads;
  o.progress = [](const std::string& line) { PrintErr("{}\n", line); };
  auto r = experiment::RunTable1(o);
  if (!r.ok()) return Fail(r.status());
  fmt::print("table1: wrote {} and {} ({} plots) in {:.0f} s\n", r->markdown_path, r->json_path, r->plots.size(),
             r->wall_seconds);
  if (r->plots.empty()) PrintErr("table1: gnuplot not found or failed; figure data and figures.gp are in {}\n", a.out);
  return 0;
}

}  // namespace

void RegisterTable1Command(CLI::App& app) {
  auto args = std::make_shared<Table1Args>();
  CLI::App* cmd = app.add_subcommand("table1", "the paper's Table 1 and figures 3-5 for a building and weather");
  AddScenarioOptions(*cmd, args->scenario);
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--seed", args->seed, "seed of every random choice")->check(plugtherm::cli::kCount);
  cmd->add_option("--days", args->days, "only the first N days of each season")->check(CLI::Range(1, 92));
  cmd->add_option("--threads", args->threads, "runs in parallel")->check(CLI::Range(1, 64));
  cmd->final_callback([args] { throw CLI::RuntimeError(RunTable1Command(*args)); });
}

}  // namespace plugtherm::sim::cli
