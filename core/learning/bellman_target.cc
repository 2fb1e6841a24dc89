#include "core/learning/bellman_target.h"

#include <algorithm>

namespace plugtherm::learning {

TargetFrame TargetRange(const NfqConfig& config, float min_cost, float max_cost) {
  const float terminal_q = static_cast<float>(config.terminal_q);
  TargetFrame f;
  f.lowest = std::min(min_cost, terminal_q);
  f.highest = std::max(max_cost, terminal_q);
  if (config.center_targets) {
    const float range = f.highest - f.lowest;
    f.lowest -= range;
    f.highest += range;
  }
  return f;
}

float BellmanTarget(const NfqConfig& config, const TargetFrame& frame, float cost, bool terminal, float next_min) {
  const float terminal_q = static_cast<float>(config.terminal_q);
  const float gamma = static_cast<float>(config.gamma);
  float t = 0;
  if (terminal)
    t = config.terminal_is_cost_held ? std::max(cost, terminal_q) : terminal_q;
  else
    t = (1.0f - gamma) * cost + gamma * (next_min - frame.centre);
  return std::clamp(t, frame.lowest, frame.highest);
}

}  // namespace plugtherm::learning
