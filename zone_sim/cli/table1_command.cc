#include "zone_sim/cli/table1_command.h"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <memory>

#include "core/util/cli_values.h"
#include "zone_sim/cli/data_paths.h"
#include "zone_sim/cli/gnuplot.h"
#include "zone_sim/cli/runs_on_slurm.h"
#include "zone_sim/cli/scenario_inputs.h"
#include "zone_sim/experiment/report.h"
#include "zone_sim/experiment/table1.h"
#include "zone_sim/experiment/table1_record.h"
#include "zone_sim/experiment/table1_report.h"
#include "core/util/console.h"

namespace plugtherm::sim::cli {
namespace {

struct Table1Args {
  ScenarioArgs scenario;
  std::string out;
  uint64_t seed = 1;
  int days = 0;
  int threads = 2;
  SlurmArgs slurm;
};

// The gnuplot script beside the figure data, then gnuplot on it; the PNGs drawn, none on failure.
std::vector<std::string> RenderPlots(const std::string& dir) {
  const std::string script(experiment::Table1GnuplotScript());
  if (!experiment::WriteText(dir + "/" + experiment::kTable1GnuplotFile, script).ok()) return {};
  if (!RunGnuplot(dir, experiment::kTable1GnuplotFile)) return {};
  std::vector<std::string> plots;
  for (const std::string& name : experiment::Table1PlotFiles()) plots.push_back(dir + "/" + name);
  return plots;
}

Result<experiment::Table1Options> MakeOptions(const Table1Args& a, const ScenarioInputs& inputs) {
  experiment::Table1Options o;
  o.building = &inputs.building;
  o.weather = &inputs.weather;
  o.tariff = inputs.Tariff();
  o.seed = a.seed;
  auto paper = inputs.Controller(control::ControllerVariant::kNfqPaper);
  if (!paper.ok()) return paper.status();
  o.paper = *paper;
  auto nfq = inputs.Controller(control::ControllerVariant::kNfq);
  if (!nfq.ok()) return nfq.status();
  o.nfq = *nfq;
  o.days = a.days;
  o.threads = a.threads;
  o.progress = [](const std::string& line) { PrintErr("{}\n", line); };
  return o;
}

Status CreateOutDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::IoError(fmt::format("cannot create {}: {}", dir, ec.message()));
  return Status::Ok();
}

int RunTable1Command(const Table1Args& a) {
  auto inputs = LoadScenario(a.scenario);
  if (!inputs.ok()) return Fail(inputs.status());
  auto o = MakeOptions(a, *inputs);
  if (!o.ok()) return Fail(o.status());
  if (a.slurm.task) {
    auto run = experiment::RunTable1Job(*o, *a.slurm.task);
    return WriteTaskResult(a.slurm, run.ok() ? Result<nlohmann::json>(experiment::Table1RecordToJson(*run)) : run.status());
  }
  if (!a.slurm.dir.empty()) {
    auto slurm = ArrayOfThisCommand(a.slurm);
    if (!slurm.ok()) return Fail(slurm.status());
    o->run_jobs = [slurm = *slurm](size_t runs) { return RunTasks(slurm, runs, &experiment::Table1RecordFromJson); };
    PrintErr("table1: {} runs as a Slurm job array in {}\n", experiment::Table1JobCount(), a.slurm.dir);
  }
  const auto start = std::chrono::steady_clock::now();  // the experiment and its report, as the text quotes
  if (Status s = CreateOutDir(a.out); !s.ok()) return Fail(s);
  auto runs = experiment::RunTable1(*o);
  if (!runs.ok()) return Fail(runs.status());
  if (Status s = experiment::WriteTable1FigureData(a.out, *runs, experiment::Table1StepsPerDay(*o)); !s.ok()) return Fail(s);
  const std::vector<std::string> plots = RenderPlots(a.out);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string json_path = a.out + "/" + experiment::kTable1JsonFile;
  const std::string md_path = a.out + "/" + experiment::kTable1MarkdownFile;
  if (Status s = experiment::WriteJson(json_path, experiment::Table1ToJson(*o, *runs)); !s.ok()) return Fail(s);
  if (Status s = experiment::WriteText(md_path, experiment::Table1ToMarkdown(*o, *runs, wall_s)); !s.ok()) return Fail(s);
  fmt::print("table1: wrote {} and {} ({} plots) in {:.0f} s\n", md_path, json_path, plots.size(), wall_s);
  if (plots.empty()) PrintErr("table1: gnuplot not found or failed; figure data and figures.gp are in {}\n", a.out);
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
  AddSlurmOptions(*cmd, args->slurm, "the table's runs");
  cmd->final_callback([args] { throw CLI::RuntimeError(RunTable1Command(*args)); });
}

}  // namespace plugtherm::sim::cli
