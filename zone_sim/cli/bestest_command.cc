#include "zone_sim/cli/bestest_command.h"

#include <fmt/format.h>
#include <memory>

#include "zone_sim/building/building_spec.h"
#include "zone_sim/cli/data_paths.h"
#include "zone_sim/experiment/bestest.h"
#include "zone_sim/experiment/report.h"
#include "zone_sim/weather/epw.h"

namespace plugtherm::sim::cli {
namespace {

struct BestestArgs {
  std::string case_name;
  std::string weather;
  std::string building;  // default: data/buildings/bestest<case>.toml
  bool json = false;
};

int RunBestestCommand(const BestestArgs& a) {
  const bool free_float = a.case_name.ends_with("ff");
  const std::string base = a.case_name.substr(0, 3);
  const std::string building = a.building.empty() ? DataPath("buildings/bestest" + base + ".toml") : a.building;
  auto spec = building::LoadBuildingSpec(building);
  if (!spec.ok()) return Fail(spec.status());
  auto epw = weather::ReadEpw(a.weather);
  if (!epw.ok()) return Fail(epw.status());
  const weather::WeatherSeries series(std::move(epw).value());
  const experiment::BestestResult r = experiment::RunBestest(*spec, series, free_float);
  if (Status s = experiment::CheckFinite({{"t_max_c", r.t_max_c},
                                          {"t_min_c", r.t_min_c},
                                          {"t_mean_c", r.t_mean_c},
                                          {"heating_mwh", r.heating_mwh},
                                          {"cooling_mwh", r.cooling_mwh},
                                          {"peak_heating_kw", r.peak_heating_kw},
                                          {"peak_cooling_kw", r.peak_cooling_kw}});
      !s.ok())
    return Fail(s);
  if (a.json) {
    if (free_float)
      fmt::print("{{\"case\": \"{}\", \"t_max_c\": {:.2f}, \"t_min_c\": {:.2f}, \"t_mean_c\": {:.2f}}}\n", a.case_name,
                 r.t_max_c, r.t_min_c, r.t_mean_c);
    else
      fmt::print(
          "{{\"case\": \"{}\", \"heating_mwh\": {:.3f}, \"cooling_mwh\": {:.3f}, \"peak_heating_kw\": {:.3f}, "
          "\"peak_cooling_kw\": {:.3f}, \"peak_heating_hour\": {}, \"peak_cooling_hour\": {}}}\n",
          a.case_name, r.heating_mwh, r.cooling_mwh, r.peak_heating_kw, r.peak_cooling_kw, r.peak_heating_hour,
          r.peak_cooling_hour);
  } else if (free_float) {
    fmt::print("case {}: air temperature max {:.1f} C, min {:.1f} C, mean {:.1f} C (hourly)\n", a.case_name, r.t_max_c,
               r.t_min_c, r.t_mean_c);
  } else {
    fmt::print("case {}: heating {:.3f} MWh (peak {:.2f} kW), sensible cooling {:.3f} MWh (peak {:.2f} kW)\n",
               a.case_name, r.heating_mwh, r.peak_heating_kw, r.cooling_mwh, r.peak_cooling_kw);
  }
  return 0;
}

}  // namespace

void RegisterBestestCommand(CLI::App& app) {
  auto args = std::make_shared<BestestArgs>();
  CLI::App* cmd = app.add_subcommand("bestest", "ASHRAE 140 case 600/900 annual loads or free-float temperatures");
  cmd->add_option("--case", args->case_name, "case")->required()->check(CLI::IsMember({"600", "900", "600ff", "900ff"}));
  cmd->add_option("--weather", args->weather, "EPW file (ASHRAE 140: 725650TYCST.epw)")->required();
  cmd->add_option("--building", args->building, "building TOML (default: the case's file in data/buildings)");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->final_callback([args] { throw CLI::RuntimeError(RunBestestCommand(*args)); });
}

}  // namespace plugtherm::sim::cli
