#include "zone_sim/cli/scenario_inputs.h"

#include "core/control/controller_config_keys.h"
#include "zone_sim/weather/epw.h"
#include "zone_sim/weather/summer_months.h"

namespace plugtherm::sim::cli {

void AddScenarioOptions(CLI::App& cmd, ScenarioArgs& args) {
  cmd.add_option("--building", args.building, "building TOML (zone_sim/data/buildings/)")->required();
  cmd.add_option("--weather", args.weather, "EPW weather file (zone_sim/data/weather/)")->required();
  cmd.add_option("--controller-config", args.controller_config,
                 "TOML of controller keys (as in deploy/config/edge.example.toml); --tradeoff and --seed win");
  cmd.add_option("--tariff", args.tariff,
                 "electricity prices, CSV FILE[:COLUMN] (time in s from 1 Jan, prices in EUR/kWh; "
                 "zone_sim/data/prices/): J's energy term becomes the cost");
}

Result<ScenarioInputs> LoadScenario(const ScenarioArgs& args) {
  auto spec = building::LoadBuildingSpec(args.building);
  if (!spec.ok()) return spec.status();
  auto epw = weather::ReadEpw(args.weather);
  if (!epw.ok()) return epw.status();
  ScenarioInputs inputs{std::move(spec).value(), weather::WeatherSeries(std::move(epw).value()), args.controller_config, {}};
  if (!args.tariff.empty()) {
    auto t = tariff::Tariff::Load(args.tariff);
    if (!t.ok()) return t.status();
    inputs.tariff = std::move(t).value();
  }
  if (auto c = inputs.Controller(control::ControllerVariant::kNfq); !c.ok()) {
    if (auto paper = inputs.Controller(control::ControllerVariant::kNfqPaper); !paper.ok()) return c.status();
  }
  return inputs;
}

Result<control::ControllerConfig> ScenarioInputs::Controller(control::ControllerVariant variant) const {
  control::ControllerConfig preset = control::PresetConfig(variant);
  const weather::SummerMonths summer = weather::WarmestHalfYear(weather.epw());
  preset.comfort.summer_first_month = summer.first;
  preset.comfort.summer_last_month = summer.last;
  return control::ControllerConfigOver(std::move(preset), controller_config);
}

}  // namespace plugtherm::sim::cli
