// The occupied step's choice of move, as a pure function of what the decision cycle knows at
// that moment: the Q values, PMV, the set-point, the time, the age of the book, the guard's
// hold and the configuration in; the action and who chose it out. No storage, no model
// fitting: the learner (DecisionCycle) hands over what it has learnt (Q values, the response
// model) and keeps the state that outlives a step.
//
// The order of the rules, each written once here:
//   nfq-paper's failsafe after a terminal cost -> the comfort guard past the limit -> the rule
//   alone while the book is younger than prior_days -> keep between decisions -> exploration ->
//   the network, departing from the rule's move only by more than switch_margin.
#pragma once

#include <optional>

#include <cstdint>
#include <limits>

#include "core/control/controller_config.h"
#include "core/control/response_model.h"
#include "core/control/setpoint_source.h"
#include "core/control/transition.h"
#include "core/learning/q_model.h"
#include "core/util/clock.h"
#include "core/util/random.h"

namespace plugtherm::control {

struct SelectorInput {
  learning::QValues q{};
  learning::StateVector state{};  // the sensors' values
  double pmv = 0;
  double setpoint_c = 0;
  LocalSeconds now = 0;
  // Step time of the book's first transition; nothing when the book is empty.
  bool book_empty = true;
  LocalSeconds book_first_time = 0;
  bool terminal = false;   // the transition just closed was terminal
  double epsilon = 0;
  // The guard's hold: until then no move `guard_away`.
  LocalSeconds guard_hold_until = std::numeric_limits<LocalSeconds>::min();
  Action guard_away = Action::kKeep;
  // No move `reversal_away` before this (ControllerConfig::reversal_hold_periods): the move
  // that would reverse the set-point's last move while its last reversal is recent.
  LocalSeconds reversal_hold_until = std::numeric_limits<LocalSeconds>::min();
  Action reversal_away = Action::kKeep;
  // What the learner has measured of the house's PMV response (may be untrained).
  const ResponseModel* response = nullptr;
  // What the occupants want: the PMV offset of the rule's target (control/occupant_preference.h).
  double preference = 0;
  // The direction the device last worked in (Observation::cooling); empty: the calendar's.
  std::optional<bool> cooling;
};

struct Selection {
  Action action = Action::kKeep;
  SetpointSource source = SetpointSource::kRule;
  // The rule's move at this step (what the rule alone would do here).
  Action rule_action = Action::kKeep;
  // The guard acted: the new hold.
  bool guard_started = false;
  LocalSeconds guard_hold_until = 0;
  Action guard_away = Action::kKeep;
};

// One occupied step's move. `rng` is drawn from only when exploration is possible, so that a
// run is reproducible from the seed.
Selection SelectAction(const ControllerConfig& config, const SelectorInput& in, Random& rng);

// The rule's move toward the trade-off's PMV target (the prior): target =
// tr^prior_exponent * (comfort_limit - guard_band) on the cheap side; one step when PMV is more
// than prior_deadband off. With a trained response model, PMV is the one it predicts for the
// end of the step under each move: with anticipate_margin the move predicted nearest the
// target, when it beats keeping by more than the margin (by anything outside the dead band);
// without, the dead band on the predicted PMV, and a move only when predicted to land nearer.
Action RuleMove(const ControllerConfig& config, const learning::StateVector& state, double pmv, double setpoint_c,
                LocalSeconds now, uint8_t allowed, const ResponseModel* response, double preference = 0,
                std::optional<bool> cooling = std::nullopt);

// The trade-off's PMV target of the rule at `now`, moved by the occupants' learnt preference.
// The cheap side is the warm one while the device cools and the cold one while it heats; with
// no direction reported, the calendar's (IsSummer: cool).
double RuleTarget(const ControllerConfig& config, LocalSeconds now, double preference = 0,
                  std::optional<bool> cooling = std::nullopt);

// The lowest Q among the allowed actions; ties go to the first (keep before a move).
Action Greedy(const learning::QValues& q, uint8_t allowed);
inline bool Allows(uint8_t allowed, Action a) { return (allowed >> static_cast<int>(a)) & 1u; }

}  // namespace plugtherm::control
