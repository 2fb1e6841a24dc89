#include "zone_sim/controllers/nfq_zone_controller.h"

namespace plugtherm::sim::controllers {

Result<std::unique_ptr<NfqZoneController>> NfqZoneController::Create(const control::ControllerConfig& config,
                                                                     const std::string& zone_id,
                                                                     const std::string& book_path) {
  std::unique_ptr<NfqZoneController> c(new NfqZoneController());
  auto book = storage::TransitionsBook::Open(book_path);
  if (!book.ok()) return book.status();
  c->book_ = std::move(book).value();
  auto cycle = control::DecisionCycle::Create(config, zone_id, c->book_.get(), &c->clock_);
  if (!cycle.ok()) return cycle.status();
  c->cycle_ = std::move(cycle).value();
  return c;
}

ControllerCommand NfqZoneController::Decide(const StepContext& ctx) {
  clock_.Set(ctx.now);
  const control::Decision d =
      ctx.manual_setpoint_c ? cycle_->StepManual(ctx.observation, *ctx.manual_setpoint_c) : cycle_->Step(ctx.observation);
  ControllerCommand cmd;
  cmd.hvac = d.hvac_on ? zone::HvacCommand::Setpoint(d.setpoint_c) : zone::HvacCommand::Off();
  cmd.setpoint_c = d.hvac_on ? d.setpoint_c : NAN;
  cmd.source = d.source;
  cmd.td_error = d.td_error;
  cmd.epsilon = d.epsilon;
  return cmd;
}

ControllerStats NfqZoneController::stats() const {
  const control::CycleStats& s = cycle_->stats();
  return {s.retrains, s.terminal_events, s.MeanSquaredTd(), cycle_->preference()};
}

}  // namespace plugtherm::sim::controllers
