// --building, --weather and --controller-config, shared by the commands that simulate a scenario.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/control/controller_config.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::cli {

struct ScenarioArgs {
  std::string building;
  std::string weather;
  std::string controller_config;  // TOML of controller keys; empty: the defaults
};

struct ScenarioInputs {
  building::BuildingSpec building;
  weather::WeatherSeries weather;
  std::string controller_config;  // the --controller-config file, empty for none
  // The variant's settings with the file's keys on top (control::ControllerConfigFor).
  Result<control::ControllerConfig> Controller(control::ControllerVariant variant) const;
};

void AddScenarioOptions(CLI::App& cmd, ScenarioArgs& args);
// Also checks that the controller file loads for the product's controller.
Result<ScenarioInputs> LoadScenario(const ScenarioArgs& args);

}  // namespace plugtherm::sim::cli
