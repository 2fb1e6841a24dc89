#include "zone_sim/cli/compare_command.h"

#include <charconv>
#include <fmt/format.h>
#include <memory>
#include <optional>

#include "zone_sim/cli/runs_on_slurm.h"
#include "zone_sim/cli/data_paths.h"
#include "zone_sim/cli/scenario_inputs.h"
#include "zone_sim/experiment/compare.h"
#include "zone_sim/experiment/compare_report.h"
#include "zone_sim/experiment/report.h"
#include "core/util/cli_values.h"
#include "core/util/console.h"

namespace plugtherm::sim::cli {
namespace {

struct CompareArgs {
  ScenarioArgs scenario;
  std::string season = "both";
  std::string seeds = "1-3";
  std::string json;
  std::vector<std::string> learning = {"nfq-paper", "pmv-rule", "nfq"};
  int days = 0;
  int threads = 2;
  std::optional<int> precondition_hours;
  SlurmArgs slurm;
};

Result<uint64_t> ParseSeed(const std::string& text) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v > 1000000)
    return Status::InvalidArgument(fmt::format("--seeds: '{}' is not a seed in 0..1000000", text));
  return v;
}

// "1-5", "1,2,7" or "3".
Result<std::vector<uint64_t>> ParseSeeds(const std::string& text) {
  std::vector<uint64_t> seeds;
  if (const size_t dash = text.find('-'); dash != std::string::npos) {
    auto lo = ParseSeed(text.substr(0, dash)), hi = ParseSeed(text.substr(dash + 1));
    if (!lo.ok()) return lo.status();
    if (!hi.ok()) return hi.status();
    if (*hi < *lo || *hi - *lo >= 100) return Status::InvalidArgument(fmt::format("--seeds: '{}' is not a range of 1..100 seeds", text));
    for (uint64_t s = *lo; s <= *hi; ++s) seeds.push_back(s);
    return seeds;
  }
  size_t from = 0;
  while (from <= text.size()) {
    const size_t comma = std::min(text.find(',', from), text.size());
    auto s = ParseSeed(text.substr(from, comma - from));
    if (!s.ok()) return s.status();
    seeds.push_back(*s);
    from = comma + 1;
  }
  return seeds;
}

int RunCompareCommand(const CompareArgs& a) {
  auto inputs = LoadScenario(a.scenario);
  if (!inputs.ok()) return Fail(inputs.status());
  auto seeds = ParseSeeds(a.seeds);
  if (!seeds.ok()) return Fail(seeds.status());
  auto nfq = inputs->Controller(control::ControllerVariant::kNfq);
  if (!nfq.ok()) return Fail(nfq.status());
  auto paper = inputs->Controller(control::ControllerVariant::kNfqPaper);
  if (!paper.ok()) return Fail(paper.status());
  experiment::CompareOptions o;
  o.building = &inputs->building;
  o.weather = &inputs->weather;
  o.tariff = inputs->Tariff();
  if (a.season != "both") o.seasons = {*experiment::ParseSeason(a.season)};
  o.seeds = *seeds;
  o.learning = a.learning;
  o.nfq = *nfq;
  o.paper = *paper;
  // Every controller's, the baselines' too (they follow the nfq config's hours).
  if (a.precondition_hours) o.nfq.precondition_hours = o.paper.precondition_hours = *a.precondition_hours;
  o.days = a.days;
  o.threads = a.threads;
  o.progress = [](const std::string& line) { PrintErr("{}\n", line); };
  if (a.slurm.task) {
    auto run = experiment::RunCompareJob(o, *a.slurm.task);
    return WriteTaskResult(a.slurm, run.ok() ? Result<nlohmann::json>(experiment::SummaryToJson(*run)) : run.status());
  }
  if (!a.slurm.dir.empty()) {
    auto slurm = ArrayOfThisCommand(a.slurm);
    if (!slurm.ok()) return Fail(slurm.status());
    o.run_jobs = [slurm = *slurm](size_t runs) { return RunTasks(slurm, runs, &experiment::SummaryFromJson); };
    PrintErr("compare: {} runs as a Slurm job array in {}\n", experiment::CompareJobCount(o), a.slurm.dir);
  }
  auto r = experiment::RunCompare(o);
  if (!r.ok()) return Fail(r.status());
  if (!a.json.empty()) {
    if (Status s = experiment::WriteJson(a.json, experiment::CompareToJson(*r)); !s.ok()) return Fail(s);
  }
  fmt::print("{}", experiment::CompareToMarkdown(*r));
  PrintErr("compare: {} cells in {:.0f} s\n", r->cells.size(), r->wall_seconds);
  return 0;
}

}  // namespace

void RegisterCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "every controller side by side on one house, over seeds and seasons");
  AddScenarioOptions(*cmd, args->scenario);
  cmd->add_option("--season", args->season, "winter, summer, both or year")
      ->check(CLI::IsMember({"winter", "summer", "both", "year"}));
  cmd->add_option("--seeds", args->seeds, "seeds: a range 1-5 or a list 1,2,7");
  cmd->add_option("--json", args->json, "every figure, per seed, as JSON");
  cmd->add_option("--learning", args->learning, "the learning controllers to run (default: nfq-paper pmv-rule nfq)")
      ->check(plugtherm::cli::kControllerName);
  cmd->add_option("--days", args->days, "only the first N days of each season")->check(CLI::Range(1, 365));
  cmd->add_option("--precondition-hours", args->precondition_hours,
                  "every controller may run the heat pump this many hours before occupancy (key precondition_hours)");
  cmd->add_option("--threads", args->threads, "runs in parallel")->check(CLI::Range(1, 64));
  AddSlurmOptions(*cmd, args->slurm, "the runs");
  cmd->final_callback([args] { throw CLI::RuntimeError(RunCompareCommand(*args)); });
}

}  // namespace plugtherm::sim::cli
