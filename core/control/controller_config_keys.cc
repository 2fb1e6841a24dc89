#include "core/control/controller_config_keys.h"

namespace plugtherm::control {
namespace {

// The network's inputs follow the features, so the shape is rebuilt after both are read.
void ReadNetworkKeys(TomlKeys& k, const FeatureConfig& features, learning::MlpShape& network) {
  const bool action_input = learning::ActionEncodingOf(network) == learning::ActionEncoding::kActionInput;
  std::string encoding = action_input ? "action_input" : "output_per_action";
  std::vector<int> hidden = network.hidden;
  k.Get("action_encoding", encoding);
  k.Get("hidden_units", hidden);
  const int n = FeatureCount(features);
  if (encoding == "action_input")
    network = learning::QNetworkShape(learning::ActionEncoding::kActionInput, hidden, n);
  else if (encoding == "output_per_action")
    network = learning::QNetworkShape(learning::ActionEncoding::kOutputPerAction, hidden, n);
  else
    k.Refuse("action_encoding", fmt::format("'output_per_action' or 'action_input', not '{}'", encoding));
}

}  // namespace

void ReadWeekScheduleKeys(TomlKeys& k, const char* text_key, const char* from_key, const char* until_key,
                          WeekSchedule& out) {
  std::string text;
  int from = -1, until = -1;
  k.Get(text_key, text);
  k.Integer(from_key, from, 0, 23);
  k.Integer(until_key, until, 1, 24);
  const bool hours = from >= 0 || until >= 0;
  const bool week = k.Present(text_key);
  if (week && hours) return k.Refuse(text_key, fmt::format("given alone: {} and {} say the same", from_key, until_key));
  if (hours && (from < 0 || until < 0)) return k.Refuse(from < 0 ? from_key : until_key, fmt::format("given with {}", from < 0 ? until_key : from_key));
  if (hours && until <= from) return k.Refuse(until_key, fmt::format("later than {} ({})", from_key, from));
  if (hours) out = WeekSchedule::EveryDay(from, until);
  if (!week) return;
  auto parsed = WeekSchedule::Parse(text);
  if (!parsed.ok()) return k.Invalid(text_key, parsed.status().message());
  out = *parsed;
}

void ReadControllerKeys(TomlKeys& k, ControllerConfig& cc) {
  std::string variant = ToString(cc.variant);
  k.Get("controller", variant);
  if (auto v = ParseControllerVariant(variant); !v.ok())
    k.Refuse("controller", fmt::format("'nfq', 'nfq-paper', 'pmv-rule' or 'nfq-network', not '{}'", variant));
  else if (*v != cc.variant)
    cc = PresetConfig(*v);
  k.Get("tradeoff", cc.tradeoff);
  k.Get("seed", cc.seed);
  k.Get("setpoint_min_c", cc.bounds.min_c);
  k.Get("setpoint_max_c", cc.bounds.max_c);
  k.Get("initial_setpoint_c", cc.initial_setpoint_c);
  k.Get("comfort_limit", cc.comfort_limit);
  k.Get("period_s", cc.period_s);
  ReadWeekScheduleKeys(k, "occupancy", "occupied_from_hour", "occupied_until_hour", cc.occupancy);
  k.Get("precondition_hours", cc.precondition_hours);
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
  k.Get("feature_setpoint", cc.features.setpoint);
  k.Get("feature_hour_of_day", cc.features.hour_of_day);
  k.Get("comfort_guard", cc.comfort_guard);
  k.Get("guard_band", cc.guard_band);
  k.Get("guard_hold_periods", cc.guard_hold_periods);
  k.Get("reversal_hold_periods", cc.reversal_hold_periods);
  k.Get("decide_every_periods", cc.decide_every_periods);
  k.Get("prior_days", cc.prior_days);
  k.Get("training_window_days", cc.training_window_days);
  k.Get("prior_deadband", cc.prior_deadband);
  k.Get("prior_is_default", cc.prior_is_default);
  k.Get("prior_exponent", cc.prior_exponent);
  k.Get("anticipate", cc.anticipate);
  k.Get("anticipate_periods", cc.anticipate_periods);
  k.Get("anticipate_margin", cc.anticipate_margin);
  k.Get("network_decides", cc.network_decides);
  k.Get("rule_between_decisions", cc.rule_between_decisions);
  k.Get("learn_preference", cc.learn_preference);
  k.Get("learn_warm_up", cc.learn_warm_up);
  k.Get("retrain_on_terminal", cc.retrain_on_terminal);
  k.Get("terminals_end_episodes", cc.terminals_end_episodes);
  k.Get("comfort_penalty", cc.comfort_penalty);
  k.Get("switch_margin", cc.switch_margin);
  k.Get("mask_bound_actions", cc.mask_bound_actions);
  k.Get("radiant_sensor", cc.radiant_sensor);
  ReadNetworkKeys(k, cc.features, cc.network);
  // pmv-rule and nfq-network keep their switches whatever the file sets, so that the agent, the
  // trainer and the simulator, each reading the file its own way, run the same controller.
  if (IsDerivedFromNfq(cc.variant)) cc = DeriveFromNfq(cc.variant, cc);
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

Result<ControllerConfig> ControllerConfigFor(ControllerVariant variant, const std::string& path) {
  return ControllerConfigOver(PresetConfig(variant), path);
}

Result<ControllerConfig> ControllerConfigOver(ControllerConfig base, const std::string& path) {
  const ControllerVariant variant = base.variant;
  ControllerConfig config = std::move(base);
  if (path.empty()) return config;
  if (Status s = LoadControllerConfig(path, config); !s.ok()) return s;
  if (config.variant != variant)
    return Status::InvalidArgument(fmt::format("{}: key controller is '{}' but '{}' was asked for", path,
                                               ToString(config.variant), ToString(variant)));
  return config;
}

}  // namespace plugtherm::control
