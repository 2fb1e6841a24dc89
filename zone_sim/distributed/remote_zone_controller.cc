#include "zone_sim/distributed/remote_zone_controller.h"

#include <cmath>

#include "core/dds/conversions.h"

namespace plugtherm::sim::distributed {

controllers::ControllerCommand RemoteZoneController::Decide(const controllers::StepContext& ctx) {
  Submit(ctx);
  return Collect();
}

void RemoteZoneController::Submit(const controllers::StepContext& ctx) {
  msg::ZoneState s;
  s.zone_id(zone_id_);
  s.step(ctx.step);
  s.time_s(ctx.now);
  dds::SetReadings(ctx.observation, s);
  step_ = ctx.step;
  // A state that does not go out gets no answer: Collect counts it as a miss. The device says
  // which way it ran, as in-process (a unit that heats and cools may cool on a winter noon).
  const bool cooling = ctx.observation.cooling.value_or(ctx.zone != nullptr && ctx.zone->mode() == zone::HvacMode::kCoolingOnly);
  (void)link_.PublishState(s, ctx.device_running_s, cooling);
}

controllers::ControllerCommand RemoteZoneController::Collect() {
  const auto sp = link_.AwaitSetpoint(zone_id_, step_);
  if (!sp) return last_;  // a miss: the HVAC keeps its last command
  ControllerCommand c;
  c.hvac = sp->hvac_on() ? zone::HvacCommand::Setpoint(sp->setpoint_c()) : zone::HvacCommand::Off();
  c.setpoint_c = sp->hvac_on() ? sp->setpoint_c() : NAN;
  c.source = static_cast<control::SetpointSource>(sp->source());
  c.td_error = NAN;
  last_ = c;
  return c;
}

controllers::ControllerStats RemoteZoneController::stats() const {
  const auto s = link_.AwaitStatus(zone_id_, step_);
  if (!s) return {};
  const double msatd = s->td_count() > 0 ? s->td_squared_sum() / static_cast<double>(s->td_count()) : 0.0;
  return {s->retrains(), s->terminal_events(), msatd};
}

}  // namespace plugtherm::sim::distributed
