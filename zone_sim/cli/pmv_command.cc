#include "zone_sim/cli/pmv_command.h"

#include <fmt/format.h>
#include <memory>

#include "core/comfort/pmv.h"
#include "core/util/console.h"
#include "core/util/cli_values.h"

namespace plugtherm::sim::cli {
namespace {

struct PmvArgs {
  comfort::PmvInputs in;
  bool json = false;
  bool strict = false;
};

int RunPmv(const PmvArgs& a) {
  auto r = comfort::ComputePmv(a.in, a.strict ? comfort::RangePolicy::kStrict : comfort::RangePolicy::kFlag);
  if (!r.ok()) {
    PrintErr("plugtherm-sim pmv: {}\n", r.status().ToString());
    return 2;
  }
  if (a.json) {
    fmt::print("{{\"pmv\": {:.4f}, \"ppd\": {:.3f}, \"out_of_range\": {}, \"out_of_range_reason\": \"{}\"}}\n", r->pmv,
               r->ppd_pct, r->out_of_range ? "true" : "false", r->out_of_range_reason);
  } else {
    fmt::print("PMV {:+.2f}  PPD {:.1f} %{}\n", r->pmv, r->ppd_pct,
               r->out_of_range ? "  (outside ISO 7730 range: " + r->out_of_range_reason + ")" : "");
  }
  return 0;
}

}  // namespace

void RegisterPmvCommand(CLI::App& app) {
  auto args = std::make_shared<PmvArgs>();
  CLI::App* cmd = app.add_subcommand("pmv", "ISO 7730 PMV and PPD for one set of conditions");
  cmd->add_option("--ta", args->in.air_temp_c, "air temperature, C")->required()->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--tr", args->in.mean_radiant_temp_c, "mean radiant temperature, C")->required()->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--vr", args->in.relative_air_speed_m_s, "relative air speed, m/s")->required()->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--rh", args->in.relative_humidity_pct, "relative humidity, %")->required()->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--met", args->in.metabolic_rate_met, "metabolic rate, met")->required()->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--clo", args->in.clothing_clo, "clothing insulation, clo")->required()->check(plugtherm::cli::kFiniteNumber);
  cmd->add_option("--wme", args->in.external_work_met, "external work, met (default 0)")->check(plugtherm::cli::kFiniteNumber);
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->add_flag("--strict", args->strict, "refuse inputs outside the ISO 7730 ranges instead of flagging them");
  cmd->final_callback([args] { throw CLI::RuntimeError(RunPmv(*args)); });
}

}  // namespace plugtherm::sim::cli
