#include "core/control/controller_config.h"

#include <cmath>
#include <fmt/format.h>

namespace plugtherm::control {

Status ValidateNfqConfig(const learning::NfqConfig& nfq) {
  if (!(nfq.gamma >= 0 && nfq.gamma < 1)) return Status::InvalidArgument("gamma must be in [0, 1)");
  if (nfq.iterations < 1 || nfq.epochs < 1)
    return Status::InvalidArgument("nfq_iterations and nfq_epochs must be at least 1");
  if (!(nfq.weight_decay >= 0 && nfq.weight_decay < 1))
    return Status::InvalidArgument(fmt::format("weight_decay {} outside [0, 1)", nfq.weight_decay));
  if (!std::isfinite(nfq.terminal_q)) return Status::InvalidArgument("terminal_q must be finite");
  return Status::Ok();
}

Status ValidateControllerConfig(const ControllerConfig& c) {
  if (!(c.tradeoff >= 0 && c.tradeoff <= 1))
    return Status::InvalidArgument(fmt::format("tradeoff {} outside 0..1", c.tradeoff));
  if (!(c.bounds.min_c <= c.bounds.max_c)) return Status::InvalidArgument("set-point bounds min exceeds max");
  if (!learning::IsQNetworkShape(c.network))
    return Status::InvalidArgument(
        "network must have 4 inputs and 3 outputs, or 5 inputs (state and action) and 1 output");
  return ValidateNfqConfig(c.nfq);
}

}  // namespace plugtherm::control
