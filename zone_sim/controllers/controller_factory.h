// Controllers by name, as the command line gives them: "rbc:C" (fixed set-point C during
// occupancy), "schedule" (heat to 21 C, cool to 25 C, off when unoccupied), "nfq" (the product's
// learning controller), "nfq-paper" (the paper's, as published), "pmv-rule" (nfq's rule alone,
// its ablation), "nfq-network" (nfq with the network deciding, the default before session 7),
// "oracle".
#pragma once

#include <memory>
#include <string>

#include "core/control/controller_config.h"
#include "zone_sim/controllers/zone_controller.h"

namespace plugtherm::sim::controllers {

struct ControllerSpec {
  enum class Kind { kFixed, kSchedule, kNfq, kOracle } kind = Kind::kFixed;
  double setpoint_c = 22;
  // kNfq: which learning controller. The others run with the nfq settings (the oracle uses its
  // bounds, comfort and trade-off).
  control::ControllerVariant variant = control::ControllerVariant::kNfq;
  std::string text;
};

Result<ControllerSpec> ParseControllerSpec(const std::string& text);

// book_path is used by the NFQ controller only; `config` must be that of spec.variant.
Result<std::unique_ptr<ZoneController>> MakeController(const ControllerSpec& spec, const control::ControllerConfig& config,
                                                       const std::string& zone_id, const std::string& book_path);

}  // namespace plugtherm::sim::controllers
