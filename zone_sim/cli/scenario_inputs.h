// --building, --weather and --controller-config, shared by the commands that simulate a scenario.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/control/controller_config.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim_cli {

struct ScenarioArgs {
  std::string building;
  std::string weather;
  std::string controller_config;  // TOML of controller keys; empty: the defaults
};

struct ScenarioInputs {
  building::BuildingSpec building;
  weather::WeatherSeries weather;
  control::ControllerConfig controller;
};

void AddScenarioOptions(CLI::App& cmd, ScenarioArgs& args);
Result<ScenarioInputs> LoadScenario(const ScenarioArgs& args);

}  // namespace plugtherm::sim_cli
