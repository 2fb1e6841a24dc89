// Runs a controller on the toy zone for some days of 10-minute steps and reports the paper's
// KPIs over occupied steps. Used by the learning test and `plugtherm-sim learn-demo`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/control/controller_config.h"
#include "zone_sim/toy/toy_zone.h"

namespace plugtherm::sim::toy {

struct ToyRunOptions {
  int days = 28;
  int score_last_days = 0;  // KPIs over the last N days only (after learning); 0: all days
  ToyWeather weather;
  ToyZoneParams zone;
  // Fixed set-point during occupied hours (a rule-based controller), or the learning
  // controller when empty.
  std::optional<double> fixed_setpoint_c;
  control::ControllerConfig controller;
  std::string book_path = ":memory:";
};

struct ToyKpis {
  double energy_kwh = 0;
  double mean_abs_pmv = 0;  // occupied steps
  double frac_abs_pmv_gt_0_75 = 0;
  int64_t occupied_steps = 0;
  int64_t retrains = 0;
  int64_t terminal_events = 0;
  double msatd = 0;
  double final_epsilon = 0;
  uint64_t seed = 0;
};

// An error if the learning controller cannot start (invalid settings, a book that does not open):
// a run that did not happen has no KPIs.
Result<ToyKpis> RunToyExperiment(const ToyRunOptions& options);

}  // namespace plugtherm::sim::toy
