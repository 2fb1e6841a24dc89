// A zone controlled by an edge agent in another process, reached through the CosimLink.
#pragma once

#include "zone_sim/controllers/zone_controller.h"
#include "zone_sim/distributed/cosim_link.h"

namespace plugtherm::sim::distributed {

class RemoteZoneController final : public controllers::ZoneController {
 public:
  RemoteZoneController(CosimLink& link, std::string zone_id) : link_(link), zone_id_(std::move(zone_id)) {}
  controllers::ControllerCommand Decide(const controllers::StepContext& ctx) override;
  void Submit(const controllers::StepContext& ctx) override;
  controllers::ControllerCommand Collect() override;
  controllers::ControllerStats stats() const override;

 private:
  using ControllerCommand = controllers::ControllerCommand;
  CosimLink& link_;
  std::string zone_id_;
  int64_t step_ = -1;
  ControllerCommand last_;
};

}  // namespace plugtherm::sim::distributed
