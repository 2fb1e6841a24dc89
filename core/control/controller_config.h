// Every setting of the learning controller, with the defaults the README justifies.
// Values fixed by the paper are marked (paper); the rest are our choices for what it leaves open.
#pragma once

#include <cstdint>
#include <string>

#include "core/control/comfort_assumptions.h"
#include "core/control/features.h"
#include "core/control/rules.h"
#include "core/control/week_schedule.h"
#include "core/learning/exploration.h"
#include "core/learning/nfq_trainer.h"
#include "core/util/status.h"

namespace plugtherm::control {

// nfq-paper: the paper's controller as published (the struct's defaults below).
// nfq: the product's default, which changes what the paper leaves open or gets wrong
// (PresetConfig; README "The default learning controller" says what each change bought).
// pmv-rule: the default's rule alone, its learning switched off (nfq with prior_days =
// kRuleAloneDays), the ablation every learning result is judged against.
// nfq-network: the default before session 7, in which the network decides after the rule's
// days (network_decides, no anticipation); kept to compare, it lost to its own rule.
enum class ControllerVariant { kNfq, kNfqPaper, kPmvRule, kNfqNetwork };
// prior_days of the rule alone: the largest the key takes (ten years).
inline constexpr int kRuleAloneDays = 3650;
const char* ToString(ControllerVariant v);
Result<ControllerVariant> ParseControllerVariant(const std::string& text);

struct ControllerConfig {
  ControllerVariant variant = ControllerVariant::kNfqPaper;
  double tradeoff = 0.5;              // (paper) 0 comfort only .. 1 energy only
  double comfort_limit = 0.75;        // (paper) |PMV| zone of function (EN 15251)
  SetpointBounds bounds;              // (paper) 20..27 C
  double initial_setpoint_c = 22.0;   // first set-point of a new controller
  int period_s = 600;                 // (paper) 10 minutes
  // (paper) controlled 06:00-21:00 every day; a home's week, e.g. "mon-fri 06-09 17-23; sat-sun
  // 08-23" (control/week_schedule.h). Keys occupancy, or occupied_from_hour + occupied_until_hour.
  WeekSchedule occupancy = WeekSchedule::EveryDay(6, 21);
  bool IsOccupied(LocalSeconds t) const { return occupancy.IsOccupied(t); }
  // The heat pump may run in the precondition_hours before occupancy begins, so the rooms are
  // warm (or cool) when people arrive, as Nest's Early-On and ecobee's Smart Recovery do. Comfort
  // is scored in occupied hours only; the energy of every hour counts. 0: off until occupancy (the
  // paper's, nfq-paper and Table 1); 4 in nfq's preset and those derived from it, which learn
  // when to start within them (learn_warm_up).
  int precondition_hours = 0;
  bool IsWarmUp(LocalSeconds t) const { return occupancy.IsLeadUp(t, precondition_hours); }
  // A learning controller learns when to start within those hours (control/warm_up.h,
  // WarmUpLeadSeconds): later when the rooms were already at the rule's target on arrival,
  // earlier when they were short of it. False: it runs all precondition_hours.
  bool learn_warm_up = false;
  // A pending transition older than this many periods is dropped rather than learned from
  // (the observation that would close it is missing).
  int max_transition_gap_periods = 2;
  ComfortAssumptions comfort;
  learning::MlpShape network;         // 4 inputs, 2 x 10 tanh, 3 linear outputs (one per action)
  learning::NfqConfig nfq;            // gamma 0.98 (paper), Rprop constants (DESIGN.md)
  learning::ExplorationConfig exploration;
  int min_transitions_to_train = 12;  // two hours of data before the first fit
  // A retrain fits the transitions of the last training_window_days days before the newest one
  // (0: the whole book, the paper's growing batch). The cost scaler still replays the whole
  // book. A house's response drifts with the season, and a window keeps a retrain's time and
  // memory bounded however old the book grows (a year's book is 50 000 transitions).
  int training_window_days = 0;
  uint64_t seed = 1;

  // Where nfq departs from the paper; every one off (the paper's rule) in nfq-paper.
  FeatureConfig features;             // inputs beyond the four sensor values
  // Whenever |PMV| > comfort_limit during occupancy, step toward comfort (within the bounds),
  // at every trade-off. Off: the paper's failsafe, only on the step after a terminal cost.
  bool comfort_guard = false;
  // With the guard: once |PMV| is within this much of the limit, the policy may not move the
  // set-point further from comfort (else it walks back into the guard, step after step).
  double guard_band = 0;
  // After the guard moved the set-point, the policy may not move it back away from comfort for
  // this many periods (else policy and guard take turns at the limit).
  int guard_hold_periods = 0;
  // After a reversal (a move against the one before it, the guard's included), no other
  // reversal for this many periods, the guard's excepted: a unit that heats and cools to one
  // set-point otherwise swaps sides every step at the trade-off's cheap side (BESTEST 900 in
  // Athens at tr = 1: 45 reversals a day), which short-cycles a real heat pump.
  int reversal_hold_periods = 0;
  // The policy (and exploration) acts every this many occupied periods and keeps the set-point
  // in between; the guard acts every period. Fewer decisions, fewer reversals.
  int decide_every_periods = 1;
  // For the first prior_days days of a book, before the network has seen the house, the
  // set-point walks toward the PMV a user of that trade-off would choose:
  //   target = tr^prior_exponent * (comfort_limit - guard_band), on the cheap side (cool in
  // winter, warm in summer), moving one step when PMV is more than prior_deadband off; no
  // exploration.
  int prior_days = 0;
  double prior_deadband = 0.15;
  double prior_exponent = 1;
  // After prior_days, the prior's move replaces "keep" as the default the policy departs from
  // only when another action's Q is lower by more than switch_margin.
  bool prior_is_default = false;
  // After prior_days, the rule acts on the PMV that the learnt response model
  // (control/response_model.h) predicts for the end of the period, not the PMV it sees.
  bool anticipate = false;
  // How far ahead it predicts: the move, then the set-point kept for the rest.
  int anticipate_periods = 1;
  // Above 0: the model's move is the one predicted nearest the target, taken only when it beats
  // keeping by more than this (PMV); 0: the rule's dead band on the predicted PMV.
  double anticipate_margin = 0;
  // After prior_days, the network decides (every decide_every_periods periods); false: the
  // rule decides every period (with anticipate, the learnt response model is the learning).
  bool network_decides = true;
  // Between the network's decisions the rule acts (true) or the set-point is kept (false).
  bool rule_between_decisions = false;
  // The rule's target follows what the occupants set by hand (control/occupant_preference.h).
  bool learn_preference = false;
  bool retrain_on_terminal = true;     // (paper) retrain after every terminal cost
  bool terminals_end_episodes = true;  // (paper) a terminal's target is not bootstrapped
  // Added to the standardised cost of a step that ends with |PMV| > comfort_limit, so the
  // learner avoids the states where the guard must act, whatever the trade-off.
  double comfort_penalty = 0;
  // Keep the set-point (or take the prior's move, prior_is_default) unless another action's Q is
  // lower by more than this (normalised-return units): a noisy fit otherwise flips the
  // set-point up and down step after step.
  double switch_margin = 0;
  // The thermostat has a globe (mean radiant) sensor, so PMV uses the measured radiant
  // temperature: the simulator then passes its zone's radiant temperature in the Observation.
  // A real agent uses a radiant reading whenever its sensors send one, and the air temperature
  // when they do not, whatever this says. Without it PMV takes the radiant temperature as the air's, and in the Athens
  // office the walls run 1.4 K warmer than the air in summer and 1.2 K colder in winter
  // (medians), so the controller settles where it feels neutral and the occupants do not.
  bool radiant_sensor = false;
  // Never choose a move past a set-point bound (it would leave the set-point as it is while
  // being learnt as a move).
  bool mask_bound_actions = false;
};

// The settings of a variant; other keys are then read on top.
ControllerConfig PresetConfig(ControllerVariant variant);
// The same controller with its learning switched off: variant pmv-rule, prior_days =
// kRuleAloneDays, every other setting as given.
ControllerConfig RuleAlone(ControllerConfig config);
// pmv-rule and nfq-network are nfq with a switch or two: whatever a file tunes for nfq, they
// keep, so that the comparison is of the switch alone.
bool IsDerivedFromNfq(ControllerVariant variant);
ControllerConfig DeriveFromNfq(ControllerVariant variant, ControllerConfig nfq);

// Values no controller can run with (tradeoff outside 0..1, gamma outside [0, 1), no epochs,
// negative weight decay, a network that is neither action encoding): an error naming the value.
Status ValidateNfqConfig(const learning::NfqConfig& nfq);
Status ValidateControllerConfig(const ControllerConfig& config);

}  // namespace plugtherm::control
