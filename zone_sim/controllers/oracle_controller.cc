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

double OracleController::EnergyTerm(const StepContext& ctx, double kwh, int64_t seconds_of_year) const {
  return ctx.tariff != nullptr ? kwh * ctx.tariff->MeanEurKwh(seconds_of_year, ctx.drivers->dt_s) : kwh;
}

void OracleController::SeedScaler(const StepContext& ctx) {
  zone::Zone z = *ctx.zone;
  const auto& steps = ctx.drivers->steps;
  for (size_t i = static_cast<size_t>(ctx.step); i < steps.size(); ++i) {
    const bool occ = Occupied(steps[i].seconds_of_year);
    const auto cmd = occ ? zone::HvacCommand::Deadband(kScheduleHeatBelowC, kScheduleCoolAboveC) : zone::HvacCommand::FrostProtected();
    const auto r = z.Step(steps[i], ctx.drivers->dt_s, cmd, (*ctx.people)[i]);
    if (occ) cost_.Observe(EnergyTerm(ctx, r.electricity_kwh, steps[i].seconds_of_year), AbsPmv(r, steps[i].seconds_of_year + ctx.drivers->dt_s));
  }
  seeded_ = true;
}

size_t OracleController::HorizonEnd(const StepContext& ctx) const {
  const auto& steps = ctx.drivers->steps;
  const size_t cap = std::min(steps.size(), static_cast<size_t>(ctx.step + horizon_));
  bool seen = false;
  for (size_t i = static_cast<size_t>(ctx.step); i < cap; ++i) {
    const bool occupied = Occupied(steps[i].seconds_of_year);
    if (seen && !occupied) return i;
    seen |= occupied;
  }
  return cap;
}

OracleController::Path OracleController::Simulate(const StepContext& ctx, const Move& move, bool off_first) const {
  zone::Zone z = *ctx.zone;
  const auto& steps = ctx.drivers->steps;
  double setpoint = setpoint_c_, total = 0, first = NAN;
  const size_t end = HorizonEnd(ctx);
  for (size_t i = static_cast<size_t>(ctx.step); i < end; ++i) {
    const bool occ = Occupied(steps[i].seconds_of_year);
    const bool warm = WarmUp(steps[i].seconds_of_year) && !(off_first && i == static_cast<size_t>(ctx.step));
    if (occ || warm) setpoint = config_.bounds.Clamp(move(z, steps[i], setpoint));
    if (std::isnan(first)) first = setpoint;
    // As the plant: an unoccupied step outside warm-up is held at the frost limit, its energy costed.
    const auto cmd = occ || warm ? zone::HvacCommand::Setpoint(setpoint) : zone::HvacCommand::FrostProtected();
    const auto r = z.Step(steps[i], ctx.drivers->dt_s, cmd, (*ctx.people)[i]);
    const double energy = EnergyTerm(ctx, r.electricity_kwh, steps[i].seconds_of_year);
    if (occ) total += cost_.Cost(energy, AbsPmv(r, steps[i].seconds_of_year + ctx.drivers->dt_s));
    else total += cost_.EnergyCost(energy);
  }
  return {total, first, off_first};
}

OracleController::Path OracleController::SetpointPath(const StepContext& ctx, double target_c, bool off_first) const {
  return Simulate(ctx, [target_c](const zone::Zone&, const zone::DriverStep&, double setpoint) {
    return StepToward(setpoint, target_c);
  }, off_first);
}

OracleController::Path OracleController::PmvPath(const StepContext& ctx, double target_pmv, bool off_first) const {
  constexpr double kDeadband = 0.1;
  return Simulate(ctx, [&](const zone::Zone& z, const zone::DriverStep& step, double setpoint) {
    auto pmv = config_.comfort.Pmv(z.air_c(), z.relative_humidity_pct(), z.mean_radiant_c(), MonthOf(step.seconds_of_year));
    if (pmv.ok() && *pmv < target_pmv - kDeadband) return setpoint + 1;
    if (pmv.ok() && *pmv > target_pmv + kDeadband) return setpoint - 1;
    return setpoint;
  }, off_first);
}

ControllerCommand OracleController::Decide(const StepContext& ctx) {
  if (!seeded_) SeedScaler(ctx);
  if (ctx.step > 0) {
    auto pmv = config_.comfort.Pmv(ctx.observation.indoor_c, ctx.observation.indoor_rh_pct, ctx.zone->mean_radiant_c(),
                                   MonthOf(ctx.drivers->steps[static_cast<size_t>(ctx.step)].seconds_of_year));
    const int64_t last_step = ctx.drivers->steps[static_cast<size_t>(ctx.step - 1)].seconds_of_year;
    cost_.Observe(EnergyTerm(ctx, ctx.observation.energy_kwh, last_step), control::AbsPmvOrWorst(pmv));
  }
  if (!ctx.occupied && !ctx.warm_up) return {zone::HvacCommand::Off(), NAN, control::SetpointSource::kUnoccupied, NAN, 0};
  Path best{std::numeric_limits<double>::infinity(), setpoint_c_};
  auto consider = [&best](const Path& p) {
    if (p.cost < best.cost) best = p;
  };
  for (bool off_first : {false, true}) {
    if (off_first && !ctx.warm_up) break;
    for (double target = config_.bounds.min_c; target <= config_.bounds.max_c + 1e-9; target += 1.0)
      consider(SetpointPath(ctx, target, off_first));
    for (int k = -6; k <= 6; ++k) consider(PmvPath(ctx, 0.1 * k, off_first));
  }
  if (best.off_first) return {zone::HvacCommand::Off(), NAN, control::SetpointSource::kUnoccupied, NAN, 0};
  setpoint_c_ = best.first_setpoint_c;
  return {zone::HvacCommand::Setpoint(setpoint_c_), setpoint_c_, Source(ctx), NAN, 0};
}

}  // namespace plugtherm::sim::controllers
