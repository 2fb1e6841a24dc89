// The baselines a user would otherwise have: a fixed set-point during occupancy (the paper's
// RBCs) and a scheduled thermostat (heat to one value, cool to another, off when unoccupied).
#pragma once

#include <cmath>

#include "zone_sim/controllers/zone_controller.h"

namespace plugtherm::sim::controllers {

// The scheduled thermostat's band (heat below, cool above, C), which also runs the oracle's
// look-ahead that seeds its cost scalers.
inline constexpr double kScheduleHeatBelowC = 21;
inline constexpr double kScheduleCoolAboveC = 25;

inline control::SetpointSource Source(const StepContext& ctx) {
  return ctx.occupied ? control::SetpointSource::kPolicy : control::SetpointSource::kWarmUp;
}

class FixedSetpointController final : public ZoneController {
 public:
  explicit FixedSetpointController(double setpoint_c) : setpoint_c_(setpoint_c) {}
  ControllerCommand Decide(const StepContext& ctx) override {
    if (!ctx.occupied && !ctx.warm_up) return {zone::HvacCommand::Off(), NAN, control::SetpointSource::kUnoccupied, NAN, 0};
    return {zone::HvacCommand::Setpoint(setpoint_c_), setpoint_c_, Source(ctx), NAN, 0};
  }

 private:
  double setpoint_c_;
};

class ScheduleController final : public ZoneController {
 public:
  ScheduleController(double heat_below_c, double cool_above_c) : heat_c_(heat_below_c), cool_c_(cool_above_c) {}
  ControllerCommand Decide(const StepContext& ctx) override {
    if (!ctx.occupied && !ctx.warm_up) return {zone::HvacCommand::Off(), NAN, control::SetpointSource::kUnoccupied, NAN, 0};
    const double shown = ctx.observation.indoor_c < heat_c_ ? heat_c_ : ctx.observation.indoor_c > cool_c_ ? cool_c_ : NAN;
    return {zone::HvacCommand::Deadband(heat_c_, cool_c_), shown, Source(ctx), NAN, 0};
  }

 private:
  double heat_c_, cool_c_;
};

}  // namespace plugtherm::sim::controllers
