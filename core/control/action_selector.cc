#include "core/control/action_selector.h"

#include <cmath>

#include "core/control/rules.h"
#include "core/control/training_set.h"

namespace plugtherm::control {
namespace {

void Forbid(uint8_t& allowed, Action a) { allowed = static_cast<uint8_t>(allowed & ~(1u << static_cast<int>(a))); }

// Whether the book is younger than prior_days (the rule alone decides).
bool InRulePeriod(const ControllerConfig& config, const SelectorInput& in) {
  if (config.prior_days <= 0) return false;
  return in.book_empty || in.now - in.book_first_time < static_cast<int64_t>(config.prior_days) * 86400;
}

// Whether the network decides at `now` (every decide_every_periods occupied periods).
bool NetworkDecidesAt(const ControllerConfig& config, LocalSeconds now) {
  if (config.decide_every_periods <= 1) return true;
  // Counted from midnight, so that every period of a day has the same phase whatever the week.
  const int64_t into_day = ((now % 86400) + 86400) % 86400;
  return (into_day / config.period_s) % config.decide_every_periods == 0;
}

// The moves the rule, the network and exploration may take: within the bounds, none away
// from comfort near the limit or during the guard's hold, and no held reversal.
uint8_t PolicyActions(const ControllerConfig& config, const SelectorInput& in) {
  uint8_t allowed = AllowedActions(config, in.setpoint_c);
  const bool near_limit = config.comfort_guard && std::fabs(in.pmv) > config.comfort_limit - config.guard_band;
  if (near_limit) Forbid(allowed, AwayFromComfort(in.pmv));
  if (in.now < in.guard_hold_until) Forbid(allowed, in.guard_away);
  // The reversal hold stops short of the guard band: there the way away from comfort is
  // forbidden above, and a held step toward comfort would wait for the guard, past the limit
  // (BESTEST 600 in Denver at tr = 1, the sun on the south glazing: 6.8 -> 8.0 % of occupied
  // steps past the limit).
  if (in.now < in.reversal_hold_until && !near_limit) Forbid(allowed, in.reversal_away);
  return allowed;
}

Action Explore(uint8_t allowed, Random& rng) {
  if (allowed == learning::kAllActions) return static_cast<Action>(rng.Below(learning::kActionCount));
  Action options[learning::kActionCount];
  uint32_t n = 0;
  for (int a = 0; a < learning::kActionCount; ++a)
    if (Allows(allowed, static_cast<Action>(a))) options[n++] = static_cast<Action>(a);
  return options[rng.Below(n)];
}

// PMV anticipate_periods ahead: the move now, then the set-point kept.
double Anticipate(const ControllerConfig& config, const ResponseModel& response, const learning::StateVector& state,
                  double pmv, double setpoint_c, Action action, LocalSeconds now) {
  double p = response.PredictNextPmv(state, pmv, setpoint_c, action, now);
  const double after = ApplyAction(setpoint_c, action, config.bounds);
  for (int k = 1; k < config.anticipate_periods; ++k)
    p = response.PredictNextPmv(state, p, after, Action::kKeep, now + static_cast<int64_t>(k) * config.period_s);
  return p;
}

}  // namespace

Action Greedy(const learning::QValues& q, uint8_t allowed) {
  Action best = Action::kKeep;
  float best_q = std::numeric_limits<float>::infinity();
  for (int a = 0; a < learning::kActionCount; ++a) {
    if (Allows(allowed, static_cast<Action>(a)) && q[static_cast<size_t>(a)] < best_q) {
      best_q = q[static_cast<size_t>(a)];
      best = static_cast<Action>(a);
    }
  }
  return best;
}

double RuleTarget(const ControllerConfig& config, LocalSeconds now, double preference, std::optional<bool> cooling) {
  const bool cools = cooling.value_or(config.comfort.IsSummer(ToCivil(now).month));
  const double cheap_side = cools ? 1.0 : -1.0;
  return cheap_side * std::pow(config.tradeoff, config.prior_exponent) * (config.comfort_limit - config.guard_band) + preference;
}

Action RuleMove(const ControllerConfig& config, const learning::StateVector& state, double pmv, double setpoint_c,
                LocalSeconds now, uint8_t allowed, const ResponseModel* response, double preference,
                std::optional<bool> cooling) {
  const double target = RuleTarget(config, now, preference, cooling);
  if (response == nullptr || !response->trained()) {
    Action a = Action::kKeep;
    if (pmv < target - config.prior_deadband) a = Action::kIncrease;
    if (pmv > target + config.prior_deadband) a = Action::kDecrease;
    return Allows(allowed, a) ? a : Action::kKeep;
  }
  // The same rule on the PMV predicted for the end of the period, and a move only where it
  // is predicted to land nearer the target than keeping.
  const double keep = Anticipate(config, *response, state, pmv, setpoint_c, Action::kKeep, now);
  if (config.anticipate_margin > 0) {
    // A tracker: the move predicted nearest the target, unless it beats keeping by less than
    // the margin; outside the dead band any gain will do (a house that answers slowly, summer's
    // small gain, must not be stranded there).
    const double keep_error = std::fabs(keep - target);
    Action best = Action::kKeep;
    double best_error = keep_error > config.prior_deadband ? keep_error : keep_error - config.anticipate_margin;
    for (Action a : {Action::kIncrease, Action::kDecrease}) {
      if (!Allows(allowed, a)) continue;
      const double error = std::fabs(Anticipate(config, *response, state, pmv, setpoint_c, a, now) - target);
      if (error < best_error) {
        best = a;
        best_error = error;
      }
    }
    return best;
  }
  if (std::fabs(keep - target) <= config.prior_deadband) return Action::kKeep;
  const Action toward = keep < target ? Action::kIncrease : Action::kDecrease;
  if (!Allows(allowed, toward)) return Action::kKeep;
  const double moved = Anticipate(config, *response, state, pmv, setpoint_c, toward, now);
  return std::fabs(moved - target) < std::fabs(keep - target) ? toward : Action::kKeep;
}

Selection SelectAction(const ControllerConfig& config, const SelectorInput& in, Random& rng) {
  Selection s;
  if (in.terminal && !config.comfort_guard) {
    s.action = FailsafeAction(in.pmv);
    s.source = SetpointSource::kFailsafe;
    return s;
  }
  // The guard may take any move within the bounds.
  if (config.comfort_guard && std::fabs(in.pmv) > config.comfort_limit) {
    const Action toward = FailsafeAction(in.pmv);
    s.action = Allows(AllowedActions(config, in.setpoint_c), toward) ? toward : Action::kKeep;
    s.source = SetpointSource::kGuard;
    if (s.action != Action::kKeep) {
      s.guard_started = true;
      s.guard_away = AwayFromComfort(in.pmv);
      s.guard_hold_until = in.now + static_cast<int64_t>(config.guard_hold_periods) * config.period_s;
    }
    return s;
  }
  const uint8_t allowed = PolicyActions(config, in);
  const bool young = InRulePeriod(config, in);
  const ResponseModel* response = !young && config.anticipate ? in.response : nullptr;
  s.rule_action = RuleMove(config, in.state, in.pmv, in.setpoint_c, in.now, allowed, response, in.preference, in.cooling);
  const SetpointSource rule_source =
      response != nullptr && response->trained() ? SetpointSource::kModel : SetpointSource::kRule;
  if (young || !config.network_decides) {
    s.action = s.rule_action;
    s.source = rule_source;
    return s;
  }
  if (!NetworkDecidesAt(config, in.now)) {
    s.action = config.rule_between_decisions ? s.rule_action : Action::kKeep;
    s.source = config.rule_between_decisions ? rule_source : SetpointSource::kKeep;
    return s;
  }
  if (rng.Uniform() < in.epsilon) {
    s.action = Explore(allowed, rng);
    s.source = SetpointSource::kExploration;
    return s;
  }
  const Action fallback = config.prior_is_default ? s.rule_action : Action::kKeep;
  const Action best = Greedy(in.q, allowed);
  const bool keep_fallback = best == fallback || (Allows(allowed, fallback) &&
                                                  in.q[static_cast<size_t>(fallback)] - in.q[static_cast<size_t>(best)] <=
                                                      config.switch_margin);
  s.action = keep_fallback ? fallback : best;
  s.source = keep_fallback && config.prior_is_default ? SetpointSource::kNetworkKeptRule : SetpointSource::kNetwork;
  return s;
}

}  // namespace plugtherm::control
