// --building, --weather, --controller-config and --tariff, shared by the commands that simulate a
// scenario.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/control/controller_config.h"
#include "core/tariff/tariff.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::cli {

struct ScenarioArgs {
  std::string building;
  std::string weather;
  std::string controller_config;  // TOML of controller keys; empty: the defaults
  std::string tariff;             // FILE[:COLUMN] (tariff::Tariff::Load); empty: none
};

struct ScenarioInputs {
  building::BuildingSpec building;
  weather::WeatherSeries weather;
  std::string controller_config;  // the --controller-config file, empty for none
  std::optional<tariff::Tariff> tariff;
  // What the runs are billed at: null without --tariff (RunOptions::tariff).
  const tariff::Tariff* Tariff() const { return tariff ? &*tariff : nullptr; }
  // The variant's settings with the file's keys on top (control::ControllerConfigFor).
  Result<control::ControllerConfig> Controller(control::ControllerVariant variant) const;
};

void AddScenarioOptions(CLI::App& cmd, ScenarioArgs& args);
// Also checks that the controller file loads for the product's controller.
Result<ScenarioInputs> LoadScenario(const ScenarioArgs& args);

}  // namespace plugtherm::sim::cli
