#include "core/control/learning_digest.h"

#include <string>

#include <fmt/format.h>

namespace plugtherm::control {
namespace {

// Hex floats print every bit, so two values differ in the text exactly when they differ.
void Put(std::string& out, const char* name, double v) { out += fmt::format("{}={:a};", name, v); }
void Put(std::string& out, const char* name, int64_t v) { out += fmt::format("{}={};", name, v); }
void Put(std::string& out, const char* name, bool v) { out += fmt::format("{}={};", name, v ? 1 : 0); }

// EVERY FIELD THAT CHANGES WHAT A RETRAIN RETURNS BELONGS HERE. When you add such a field to
// ControllerConfig, NfqConfig, RpropConfig or MlpShape, add one line for it; otherwise a trainer
// with another value answers the agent with weights that differ from its local fallback's.
// Left out on purpose: what the request itself carries (tradeoff, seed), what the agent alone
// uses (min_transitions_to_train only decides when to ask; comfort and exploration settings act
// before a transition is stored, and the book holds their results).
std::string CanonicalLearningText(const ControllerConfig& c) {
  std::string out = "plugtherm-learning-v1;";
  Put(out, "network.inputs", int64_t{c.network.inputs});
  for (int units : c.network.hidden) Put(out, "network.hidden", int64_t{units});
  Put(out, "network.outputs", int64_t{c.network.outputs});
  const learning::NfqConfig& n = c.nfq;
  Put(out, "nfq.gamma", n.gamma);
  Put(out, "nfq.iterations", int64_t{n.iterations});
  Put(out, "nfq.epochs", int64_t{n.epochs});
  Put(out, "nfq.terminal_q", n.terminal_q);
  Put(out, "nfq.terminal_is_cost_held", n.terminal_is_cost_held);
  Put(out, "nfq.warm_start", n.warm_start);
  Put(out, "nfq.weight_decay", n.weight_decay);
  Put(out, "nfq.center_targets", n.center_targets);
  Put(out, "rprop.eta_plus", double{n.rprop.eta_plus});
  Put(out, "rprop.eta_minus", double{n.rprop.eta_minus});
  Put(out, "rprop.initial_step", double{n.rprop.initial_step});
  Put(out, "rprop.min_step", double{n.rprop.min_step});
  Put(out, "rprop.max_step", double{n.rprop.max_step});
  Put(out, "period_s", int64_t{c.period_s});
  Put(out, "training_window_days", int64_t{c.training_window_days});
  Put(out, "features.setpoint", c.features.setpoint);
  Put(out, "features.hour_of_day", c.features.hour_of_day);
  Put(out, "terminals_end_episodes", c.terminals_end_episodes);
  Put(out, "comfort_penalty", c.comfort_penalty);
  Put(out, "comfort_limit", c.comfort_limit);
  Put(out, "mask_bound_actions", c.mask_bound_actions);
  Put(out, "bounds.min_c", c.bounds.min_c);
  Put(out, "bounds.max_c", c.bounds.max_c);
  return out;
}

uint64_t Fnv1a64(const std::string& text) {
  uint64_t h = 14695981039346656037ULL;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

uint64_t LearningConfigDigest(const ControllerConfig& config) { return Fnv1a64(CanonicalLearningText(config)); }

}  // namespace plugtherm::control
