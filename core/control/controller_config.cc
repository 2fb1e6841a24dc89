#include "core/control/controller_config.h"

#include <cmath>
#include <fmt/format.h>

#include "core/util/range_check.h"

namespace plugtherm::control {

const char* ToString(ControllerVariant v) {
  switch (v) {
    case ControllerVariant::kNfq: return "nfq";
    case ControllerVariant::kNfqPaper: return "nfq-paper";
    case ControllerVariant::kPmvRule: return "pmv-rule";
    case ControllerVariant::kNfqNetwork: return "nfq-network";
  }
  return "unknown";
}

Result<ControllerVariant> ParseControllerVariant(const std::string& text) {
  if (text == "nfq") return ControllerVariant::kNfq;
  if (text == "nfq-paper") return ControllerVariant::kNfqPaper;
  if (text == "pmv-rule") return ControllerVariant::kPmvRule;
  if (text == "nfq-network") return ControllerVariant::kNfqNetwork;
  return Status::InvalidArgument(fmt::format("controller '{}': 'nfq', 'nfq-paper', 'pmv-rule' or 'nfq-network'", text));
}

ControllerConfig RuleAlone(ControllerConfig nfq) {
  nfq.variant = ControllerVariant::kPmvRule;
  nfq.prior_days = kRuleAloneDays;
  return nfq;
}

bool IsDerivedFromNfq(ControllerVariant v) { return v == ControllerVariant::kPmvRule || v == ControllerVariant::kNfqNetwork; }

ControllerConfig DeriveFromNfq(ControllerVariant variant, ControllerConfig nfq) {
  if (variant == ControllerVariant::kPmvRule) return RuleAlone(std::move(nfq));
  if (variant == ControllerVariant::kNfqNetwork) {
    nfq.variant = variant;
    nfq.anticipate = false;
    nfq.network_decides = true;
  }
  return nfq;
}

ControllerConfig PresetConfig(ControllerVariant variant) {
  ControllerConfig c;
  c.variant = variant;
  if (variant == ControllerVariant::kNfqPaper) return c;
  if (IsDerivedFromNfq(variant)) return DeriveFromNfq(variant, PresetConfig(ControllerVariant::kNfq));
  c.features = {.setpoint = true, .hour_of_day = true};
  c.network = learning::QNetworkShape(learning::ActionEncoding::kActionInput, {10, 10}, FeatureCount(c.features));
  c.nfq.gamma = 0.9;
  c.comfort_guard = true;
  c.guard_band = 0.15;
  c.guard_hold_periods = 6;
  c.reversal_hold_periods = 10;
  c.decide_every_periods = 3;
  c.prior_days = 7;
  c.training_window_days = 28;
  c.prior_is_default = true;
  c.prior_exponent = 3;
  c.switch_margin = 0.05;
  c.exploration.sigma = 1.0;
  c.retrain_on_terminal = false;
  c.terminals_end_episodes = false;
  c.comfort_penalty = 1.0;
  c.mask_bound_actions = true;
  c.radiant_sensor = true;
  // After the rule's days the rule acts on the PMV its learnt response model predicts; the
  // network is still trained and its Q reported, but does not decide (README: it lost to the
  // rule in 4 of 6 Athens cells, the anticipating rule beats it).
  c.anticipate = true;
  c.anticipate_margin = 0.05;
  c.network_decides = false;
  c.learn_preference = true;
  // Rooms warm when people arrive, as owners of Nest or ecobee expect, and when to start within
  // these hours is learnt per period (README "A real home's control problem": against a fixed
  // 2 hours it won 9 of 12 cells of the office and the home, tied 2 and lost 1 % in one).
  c.precondition_hours = 4;
  c.learn_warm_up = true;
  return c;
}

namespace {

double D(int v) { return static_cast<double>(v); }

}  // namespace

Status ValidateNfqConfig(const learning::NfqConfig& nfq) {
  if (!(nfq.gamma >= 0 && nfq.gamma < 1)) return Status::InvalidArgument("gamma must be in [0, 1)");
  if (nfq.iterations < 1 || nfq.epochs < 1)
    return Status::InvalidArgument("nfq_iterations and nfq_epochs must be at least 1");
  if (!(nfq.weight_decay >= 0 && nfq.weight_decay < 1))
    return Status::InvalidArgument(fmt::format("weight_decay {} outside [0, 1)", nfq.weight_decay));
  // Upper bounds keep a typo from hanging a retrain (1e9 epochs) on a Pi.
  return CheckRanges({{"nfq_iterations", D(nfq.iterations), 1, 1000},
                      {"nfq_epochs", D(nfq.epochs), 1, 10000},
                      {"terminal_q", nfq.terminal_q, -100, 100}});
}

Status ValidateControllerConfig(const ControllerConfig& c) {
  if (Status s = CheckRanges({{"tradeoff", c.tradeoff, 0, 1}}); !s.ok()) return s;
  if (!(c.bounds.min_c <= c.bounds.max_c)) return Status::InvalidArgument("set-point bounds min exceeds max");
  if (!learning::IsQNetworkShape(c.network) || learning::FeatureCountOf(c.network) != FeatureCount(c.features))
    return Status::InvalidArgument(fmt::format(
        "network must have {} inputs and 3 outputs, or {} inputs (features and action) and 1 output", FeatureCount(c.features),
        FeatureCount(c.features) + 1));
  if (c.network.hidden.size() > 8) return Status::InvalidArgument("hidden_units: at most 8 hidden layers");
  for (int units : c.network.hidden)
    if (units < 1 || units > learning::kMaxLayerWidth)
      return Status::InvalidArgument(fmt::format("hidden_units: {} units outside 1..{}", units, learning::kMaxLayerWidth));
  const ComfortAssumptions& a = c.comfort;
  if (Status s = CheckRanges({
          {"setpoint_min_c", c.bounds.min_c, kSetpointLowestC, kSetpointHighestC},
          {"setpoint_max_c", c.bounds.max_c, kSetpointLowestC, kSetpointHighestC},
          {"initial_setpoint_c", c.initial_setpoint_c, c.bounds.min_c, c.bounds.max_c},
          {"comfort_limit", c.comfort_limit, 0.05, 3},
          {"period_s", D(c.period_s), 1, 3600},
          {"precondition_hours", D(c.precondition_hours), 0, 12},
          {"min_transitions_to_train", D(c.min_transitions_to_train), 1, 100000},
          {"metabolic_rate_met", a.metabolic_rate_met, 0.8, 4},
          {"air_speed_m_s", a.air_speed_m_s, 0, 1},
          {"clothing_winter_clo", a.clothing_winter_clo, 0, 2},
          {"clothing_summer_clo", a.clothing_summer_clo, 0, 2},
          {"summer_first_month", D(a.summer_first_month), 1, 12},
          {"summer_last_month", D(a.summer_last_month), 1, 12},
          {"exploration_sigma", c.exploration.sigma, 1e-3, 100},
          {"exploration_floor", c.exploration.floor, 0, 1},
          {"comfort_penalty", c.comfort_penalty, 0, 100},
          {"guard_band", c.guard_band, 0, c.comfort_limit},
          {"guard_hold_periods", D(c.guard_hold_periods), 0, 1000},
          {"reversal_hold_periods", D(c.reversal_hold_periods), 0, 1000},
          {"decide_every_periods", D(c.decide_every_periods), 1, 144},
          {"prior_days", D(c.prior_days), 0, kRuleAloneDays},
          {"training_window_days", D(c.training_window_days), 0, 3650},
          {"prior_deadband", c.prior_deadband, 0.01, 1},
          {"prior_exponent", c.prior_exponent, 0.1, 10},
          {"anticipate_periods", D(c.anticipate_periods), 1, 12},
          {"anticipate_margin", c.anticipate_margin, 0, 1},
          {"switch_margin", c.switch_margin, 0, 10},
      });
      !s.ok())
    return s;
  if (c.occupancy.OccupiedHoursPerWeek() == 0) return Status::InvalidArgument("occupancy: no occupied hour in the week");
  return ValidateNfqConfig(c.nfq);
}

}  // namespace plugtherm::control
