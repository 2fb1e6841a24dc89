// The paper's Table 1 experiment (sections 5-6): for winter and summer, the fixed set-points
// 20..27 C, a scheduled thermostat, the oracle and both learning controllers (nfq-paper, the
// paper's method as published, and nfq, the product's) at tr = 0, 0.5, 1, with energy and
// comfort savings against the mean of the fixed set-points, side by side with the paper's figures; written as table1.json and table1.md, plus the data and gnuplot scripts
// of figures 3-5 and, when gnuplot is installed, their PNGs.
#pragma once

#include <functional>
#include <string>

#include "core/control/controller_config.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/weather_series.h"

namespace plugtherm::sim::experiment {

struct Table1Options {
  const building::BuildingSpec* building = nullptr;
  const weather::WeatherSeries* weather = nullptr;
  std::string out_dir;
  uint64_t seed = 1;
  // The learning controllers' settings; tradeoff and seed are set per run.
  control::ControllerConfig paper;  // nfq-paper
  control::ControllerConfig nfq;    // nfq
  int days = 0;     // 0: whole seasons
  int threads = 2;
  std::function<void(const std::string&)> progress;
};

struct Table1Summary {
  std::string markdown_path, json_path;
  std::vector<std::string> plots;  // PNGs written
  double wall_seconds = 0;
};

Result<Table1Summary> RunTable1(const Table1Options& options);

}  // namespace plugtherm::sim::experiment
