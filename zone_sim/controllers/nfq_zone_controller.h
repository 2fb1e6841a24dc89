// The learning controller of core/ driving a simulated zone: the decision cycle on the
// simulator's clock; when it says the HVAC is on, the heat pump conditions to its set-point.
#pragma once

#include <memory>

#include "core/control/decision_cycle.h"
#include "core/storage/transitions_book.h"
#include "zone_sim/controllers/zone_controller.h"

namespace plugtherm::sim::controllers {

class NfqZoneController final : public ZoneController {
 public:
  // book_path ":memory:" keeps the Transitions Book in memory.
  static Result<std::unique_ptr<NfqZoneController>> Create(const control::ControllerConfig& config,
                                                           const std::string& zone_id, const std::string& book_path);
  ControllerCommand Decide(const StepContext& ctx) override;
  ControllerStats stats() const override;
  const control::DecisionCycle& cycle() const { return *cycle_; }

 private:
  NfqZoneController() : clock_(0) {}
  ManualClock clock_;
  std::unique_ptr<storage::TransitionsBook> book_;
  std::unique_ptr<control::DecisionCycle> cycle_;
};

}  // namespace plugtherm::sim::controllers
