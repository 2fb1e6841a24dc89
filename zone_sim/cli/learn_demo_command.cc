#include "zone_sim/cli/learn_demo_command.h"

#include <fmt/format.h>
#include <memory>

#include "core/util/cli_values.h"
#include "zone_sim/cli/data_paths.h"
#include "zone_sim/toy/toy_experiment.h"

namespace plugtherm::sim::cli {
namespace {

struct DemoArgs {
  int days = 28;
  uint64_t seed = 1;
  std::string book = ":memory:";
};

void PrintRow(const std::string& name, const toy::ToyKpis& k) {
  fmt::print("{:<14} {:>10.1f} {:>12.3f} {:>12.1f} {:>9} {:>9}\n", name, k.energy_kwh, k.mean_abs_pmv,
             100.0 * k.frac_abs_pmv_gt_0_75, k.retrains, k.terminal_events);
}

int RunDemo(const DemoArgs& a) {
  fmt::print("learn-demo: toy zone, synthetic winter weather, {} days, seed {}\n", a.days, a.seed);
  fmt::print("{:<14} {:>10} {:>12} {:>12} {:>9} {:>9}\n", "controller", "energy kWh", "mean |PMV|", "|PMV|>0.75 %",
             "retrains", "terminal");
  toy::ToyRunOptions o;
  o.days = a.days;
  o.controller.seed = a.seed;
  double rbc_energy = 0, rbc_pmv = 0;
  for (int sp = 20; sp <= 27; ++sp) {
    o.fixed_setpoint_c = sp;
    auto run = toy::RunToyExperiment(o);
    if (!run.ok()) return Fail(run.status());
    const toy::ToyKpis& k = *run;
    rbc_energy += k.energy_kwh / 8;
    rbc_pmv += k.mean_abs_pmv / 8;
    PrintRow(fmt::format("rbc:{}", sp), k);
  }
  o.fixed_setpoint_c.reset();
  for (double tr : {0.0, 0.5, 1.0}) {
    o.controller.tradeoff = tr;
    o.book_path = a.book == ":memory:" ? a.book : fmt::format("{}.tr{}", a.book, tr);
    auto run = toy::RunToyExperiment(o);
    if (!run.ok()) return Fail(run.status());
    const toy::ToyKpis& k = *run;
    PrintRow(fmt::format("nfq tr={}", tr), k);
    fmt::print("{:<14} energy savings vs RBC mean {:+.1f} %, comfort savings {:+.1f} %\n", "",
               100 * (1 - k.energy_kwh / rbc_energy), 100 * (1 - k.mean_abs_pmv / rbc_pmv));
  }
  return 0;
}

}  // namespace

void RegisterLearnDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("learn-demo", "NFQ controller vs fixed set-points on the toy zone");
  cmd->add_option("--days", args->days, "simulated days")->check(CLI::Range(1, 365));
  cmd->add_option("--seed", args->seed, "seed of every random choice")->check(plugtherm::cli::kCount);
  cmd->add_option("--book", args->book, "Transitions Book path prefix (default: in memory)");
  cmd->final_callback([args] { throw CLI::RuntimeError(RunDemo(*args)); });
}

}  // namespace plugtherm::sim::cli
