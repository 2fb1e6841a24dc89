#include "core/control/controller_config.h"

#include <cmath>
#include <fmt/format.h>

namespace plugtherm::control {

const char* ToString(ControllerVariant v) { return v == ControllerVariant::kNfq ? "nfq" : "nfq-paper"; }

Result<ControllerVariant> ParseControllerVariant(const std::string& text) {
  if (text == "nfq") return ControllerVariant::kNfq;
  if (text == "nfq-paper") return ControllerVariant::kNfqPaper;
  return Status::InvalidArgument(fmt::format("controller '{}': 'nfq' or 'nfq-paper'", text));
}

ControllerConfig PresetConfig(ControllerVariant variant) {
  ControllerConfig c;
  c.variant = variant;
  if (variant == ControllerVariant::kNfqPaper) return c;
  c.features = {.setpoint = true, .hour_of_day = true};
  c.network = learning::QNetworkShape(learning::ActionEncoding::kActionInput, {10, 10}, FeatureCount(c.features));
  c.nfq.gamma = 0.9;
  c.comfort_guard = true;
  c.guard_band = 0.15;
  c.guard_hold_periods = 6;
  c.decide_every_periods = 3;
  c.prior_days = 7;
  c.prior_is_default = true;
  c.prior_exponent = 3;
  c.switch_margin = 0.05;
  c.exploration.sigma = 1.0;
  c.retrain_on_terminal = false;
  c.terminals_end_episodes = false;
  c.comfort_penalty = 1.0;
  c.mask_bound_actions = true;
  c.radiant_sensor = true;
  return c;
}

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
  if (!learning::IsQNetworkShape(c.network) || learning::FeatureCountOf(c.network) != FeatureCount(c.features))
    return Status::InvalidArgument(fmt::format(
        "network must have {} inputs and 3 outputs, or {} inputs (features and action) and 1 output", FeatureCount(c.features),
        FeatureCount(c.features) + 1));
  if (!(c.comfort_penalty >= 0 && c.comfort_penalty <= 100))
    return Status::InvalidArgument(fmt::format("comfort_penalty {} outside 0..100", c.comfort_penalty));
  if (!(c.guard_band >= 0 && c.guard_band <= c.comfort_limit))
    return Status::InvalidArgument(fmt::format("guard_band {} outside 0..comfort_limit", c.guard_band));
  if (c.guard_hold_periods < 0 || c.guard_hold_periods > 1000)
    return Status::InvalidArgument(fmt::format("guard_hold_periods {} outside 0..1000", c.guard_hold_periods));
  if (c.decide_every_periods < 1 || c.decide_every_periods > 144)
    return Status::InvalidArgument(fmt::format("decide_every_periods {} outside 1..144", c.decide_every_periods));
  if (c.prior_days < 0 || c.prior_days > 3650)
    return Status::InvalidArgument(fmt::format("prior_days {} outside 0..3650", c.prior_days));
  if (!(c.prior_deadband > 0 && c.prior_deadband <= 1))
    return Status::InvalidArgument(fmt::format("prior_deadband {} outside (0, 1]", c.prior_deadband));
  if (!(c.prior_exponent >= 0.1 && c.prior_exponent <= 10))
    return Status::InvalidArgument(fmt::format("prior_exponent {} outside 0.1..10", c.prior_exponent));
  if (!(c.switch_margin >= 0 && c.switch_margin <= 10))
    return Status::InvalidArgument(fmt::format("switch_margin {} outside 0..10", c.switch_margin));
  return ValidateNfqConfig(c.nfq);
}

}  // namespace plugtherm::control
