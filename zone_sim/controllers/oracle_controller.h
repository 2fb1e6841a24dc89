// The limit to measure the learning controller against: model-predictive control that knows
// the simulator's zone model, the coming weather and the occupants. With the learning
// controllers' action set (keep, +1 C, -1 C within the bounds) and their cost (trade-off of
// standardised energy and |PMV|), it compares, over a receding horizon, two families of paths
// and takes the first step of the best: walk the set-point to one value and hold it there
// (8 paths), and move it one step whenever PMV is more than 0.1 from one target PMV in
// -0.6..0.6 (13 paths, which is how nfq's prior moves). The horizon is the day ahead: to the end
// of the next occupied period (the current one while occupied), at most max_horizon_steps, so a
// warm-up is planned with the whole day it serves in view. In a warm-up step every path is also
// weighed starting one step later, the heat pump off until then: the oracle picks its own start
// time, as the baselines are shown at their best one.
// Its scaler is seeded from a pilot run of the season under a scheduled thermostat, then keeps
// learning online as the NFQ controller's does. With a tariff its energy term is the bill, as J's
// is (experiment/objective.h): it sees the prices ahead.
#pragma once

#include <functional>

#include "core/control/controller_config.h"
#include "core/control/cost_model.h"
#include "zone_sim/controllers/zone_controller.h"

namespace plugtherm::sim::controllers {

class OracleController final : public ZoneController {
 public:
  OracleController(const control::ControllerConfig& config, int max_horizon_steps = 144)
      : config_(config), horizon_(max_horizon_steps), cost_(config.tradeoff),
        setpoint_c_(config.bounds.Clamp(config.initial_setpoint_c)) {}
  ControllerCommand Decide(const StepContext& ctx) override;

 private:
  bool Occupied(int64_t seconds_of_year) const;
  bool WarmUp(int64_t seconds_of_year) const;
  double AbsPmv(const zone::ZoneStepResult& r, int64_t seconds_of_year) const;
  // J's energy term of a step that used `kwh` from `seconds_of_year`: the kWh, or their cost.
  double EnergyTerm(const StepContext& ctx, double kwh, int64_t seconds_of_year) const;
  void SeedScaler(const StepContext& ctx);
  // The step after the end of the next occupied period, at most horizon_ steps ahead.
  size_t HorizonEnd(const StepContext& ctx) const;
  // The cost of a path and its first set-point.
  struct Path {
    double cost;
    double first_setpoint_c;
    bool off_first = false;  // the heat pump stays off this step (a later start)
  };
  // The next set-point of a path, from the simulated zone before the step.
  using Move = std::function<double(const zone::Zone&, const zone::DriverStep&, double setpoint_c)>;
  // `off_first`: the step itself off (frost protected), the path from the next.
  Path Simulate(const StepContext& ctx, const Move& move, bool off_first) const;
  Path SetpointPath(const StepContext& ctx, double target_c, bool off_first) const;
  Path PmvPath(const StepContext& ctx, double target_pmv, bool off_first) const;

  control::ControllerConfig config_;
  int horizon_;
  control::CostModel cost_;
  double setpoint_c_;
  bool seeded_ = false;
};

}  // namespace plugtherm::sim::controllers
