#include "zone_sim/controllers/oracle_controller.h"

#include <cmath>
#include <limits>

#include "core/util/clock.h"
#include "zone_sim/controllers/rule_based.h"

namespace plugtherm::sim::controllers {
namespace {

int MonthOf(int64_t seconds_of_year) { return ToCivil(zone::kYearStart + seconds_of_year).month; }

double StepToward(double from_c, double target_c) {
  if (target_c > from_c + 0.5) return from_c + 1.0;
  if (target_c < from_c - 0.5) return from_c - 1.0;
  return from_c;
}

}  // namespace

bool OracleController::Occupied(int64_t seconds_of_year) const {
  return config_.IsOccupied(zone::kYearStart + seconds_of_year);
}

bool OracleController::WarmUp(int64_t seconds_of_year) const {
  return config_.IsWarmUp(zone::kYearStart + seconds_of_year);
}

double OracleController::AbsPmv(const zone::ZoneStepResult& r, int64_t seconds_of_year) const {
  auto pmv = config_.comfort.Pmv(r.air_c, r.relative_humidity_pct, r.mean_radiant_c, MonthOf(seconds_of_year));
  return control::AbsPmvOrWorst(pmv);
}

void OracleController::SeedScaler(const StepContext& ctx) {
  zone::Zone z = *ctx.zone;
  const auto& steps = ctx.drivers->steps;
  for (size_t i = static_cast<size_t>(ctx.step); i < steps.size(); ++i) {
    const bool occ = Occupied(steps[i].seconds_of_year);
    const auto cmd = occ ? zone::HvacCommand::Deadband(kScheduleHeatBelowC, kScheduleCoolAboveC) : zone::HvacCommand::FrostProtected();
    const auto r = z.Step(steps[i], ctx.drivers->dt_s, cmd, (*ctx.people)[i]);
    if (occ) cost_.Observe(r.electricity_kwh, AbsPmv(r, steps[i].seconds_of_year + ctx.drivers->dt_s));
  }
  seeded_ = true;
}

OracleController::Path OracleController::Simulate(const StepContext& ctx, const Move& move) const {
  zone::Zone z = *ctx.zone;
  const auto& steps = ctx.drivers->steps;
  double setpoint = setpoint_c_, total = 0, first = NAN;
  const size_t end = std::min(steps.size(), static_cast<size_t>(ctx.step + horizon_));
  for (size_t i = static_cast<size_t>(ctx.step); i < end; ++i) {
    const bool occ = Occupied(steps[i].seconds_of_year);
    const bool warm = WarmUp(steps[i].seconds_of_year);
    if (occ || warm) setpoint = config_.bounds.Clamp(move(z, steps[i], setpoint));
    if (std::isnan(first)) first = setpoint;
    // As the plant: an unoccupied step outside warm-up is held at the frost limit, its energy costed.
    const auto cmd = occ || warm ? zone::HvacCommand::Setpoint(setpoint) : zone::HvacCommand::FrostProtected();
    const auto r = z.Step(steps[i], ctx.drivers->dt_s, cmd, (*ctx.people)[i]);
    if (occ) total += cost_.Cost(r.electricity_kwh, AbsPmv(r, steps[i].seconds_of_year + ctx.drivers->dt_s));
    else total += cost_.EnergyCost(r.electricity_kwh);
  }
  return {total, first};
}

OracleController::Path OracleController::SetpointPath(const StepContext& ctx, double target_c) const {
  return Simulate(ctx, [target_c](const zone::Zone&, const zone::DriverStep&, double setpoint) {
    return StepToward(setpoint, target_c);
  });
}

OracleController::Path OracleController::PmvPath(const StepContext& ctx, double target_pmv) const {
  constexpr double kDeadband = 0.1;
  return Simulate(ctx, [&](const zone::Zone& z, const zone::DriverStep& step, double setpoint) {
    auto pmv = config_.comfort.Pmv(z.air_c(), z.relative_humidity_pct(), z.mean_radiant_c(), MonthOf(step.seconds_of_year));
    if (pmv.ok() && *pmv < target_pmv - kDeadband) return setpoint + 1;
    if (pmv.ok() && *pmv > target_pmv + kDeadband) return setpoint - 1;
    return setpoint;
  });
}

ControllerCommand OracleController::Decide(const StepContext& ctx) {
  if (!seeded_) SeedScaler(ctx);
  if (ctx.step > 0) {
    auto pmv = config_.comfort.Pmv(ctx.observation.indoor_c, ctx.observation.indoor_rh_pct, ctx.zone->mean_radiant_c(),
                                   MonthOf(ctx.drivers->steps[static_cast<size_t>(ctx.step)].seconds_of_year));
    cost_.Observe(ctx.observation.energy_kwh, control::AbsPmvOrWorst(pmv));
  }
  if (!ctx.occupied && !ctx.warm_up) return {zone::HvacCommand::Off(), NAN, control::SetpointSource::kUnoccupied, NAN, 0};
  Path best{std::numeric_limits<double>::infinity(), setpoint_c_};
  auto consider = [&best](const Path& p) {
    if (p.cost < best.cost) best = p;
  };
  for (double target = config_.bounds.min_c; target <= config_.bounds.max_c + 1e-9; target += 1.0)
    consider(SetpointPath(ctx, target));
  for (int k = -6; k <= 6; ++k) consider(PmvPath(ctx, 0.1 * k));
  setpoint_c_ = best.first_setpoint_c;
  return {zone::HvacCommand::Setpoint(setpoint_c_), setpoint_c_, Source(ctx), NAN, 0};
}

}  // namespace plugtherm::sim::controllers
