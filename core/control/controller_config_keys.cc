#include "core/control/controller_config_keys.h"

namespace plugtherm::control {
namespace {

void ReadNetworkKeys(TomlKeys& k, learning::MlpShape& network) {
  const bool action_input = learning::ActionEncodingOf(network) == learning::ActionEncoding::kActionInput;
  std::string encoding = action_input ? "action_input" : "output_per_action";
  std::vector<int> hidden = network.hidden;
  k.Get("action_encoding", encoding);
  k.Get("hidden_units", hidden);
  if (encoding == "action_input")
    network = learning::QNetworkShape(learning::ActionEncoding::kActionInput, hidden);
  else if (encoding == "output_per_action")
    network = learning::QNetworkShape(learning::ActionEncoding::kOutputPerAction, hidden);
  else
    k.Refuse("action_encoding", fmt::format("'output_per_action' or 'action_input', not '{}'", encoding));
}

}  // namespace

void ReadControllerKeys(TomlKeys& k, ControllerConfig& cc) {
  k.Get("tradeoff", cc.tradeoff);
  k.Get("seed", cc.seed);
  k.Get("setpoint_min_c", cc.bounds.min_c);
  k.Get("setpoint_max_c", cc.bounds.max_c);
  k.Get("initial_setpoint_c", cc.initial_setpoint_c);
  k.Get("comfort_limit", cc.comfort_limit);
  k.Get("period_s", cc.period_s);
  k.Get("occupied_from_hour", cc.occupied_from_hour);
  k.Get("occupied_until_hour", cc.occupied_until_hour);
  k.Get("metabolic_rate_met", cc.comfort.metabolic_rate_met);
  k.Get("air_speed_m_s", cc.comfort.air_speed_m_s);
  k.Get("clothing_winter_clo", cc.comfort.clothing_winter_clo);
  k.Get("clothing_summer_clo", cc.comfort.clothing_summer_clo);
  k.Get("summer_first_month", cc.comfort.summer_first_month);
  k.Get("summer_last_month", cc.comfort.summer_last_month);
  k.Get("gamma", cc.nfq.gamma);
  k.Get("nfq_iterations", cc.nfq.iterations);
  k.Get("nfq_epochs", cc.nfq.epochs);
  k.Get("terminal_q", cc.nfq.terminal_q);
  k.Get("terminal_is_cost_held", cc.nfq.terminal_is_cost_held);
  k.Get("warm_start", cc.nfq.warm_start);
  k.Get("weight_decay", cc.nfq.weight_decay);
  k.Get("center_targets", cc.nfq.center_targets);
  k.Get("exploration_sigma", cc.exploration.sigma);
  k.Get("exploration_floor", cc.exploration.floor);
  ReadNetworkKeys(k, cc.network);
}

Status LoadControllerConfig(const std::string& path, ControllerConfig& config) {
  auto table = ParseTomlFile(path);
  if (!table.ok()) return table.status();
  TomlKeys keys(*table, path);
  ReadControllerKeys(keys, config);
  if (Status s = keys.Finish(); !s.ok()) return s;
  if (Status s = ValidateControllerConfig(config); !s.ok()) return Status::InvalidArgument(path + ": " + s.message());
  return Status::Ok();
}

}  // namespace plugtherm::control
