// The one Bellman target of NFQ, in normalised-return units: what the trainer fits Q(s, a) to,
// and what the decision cycle measures its TD error (and so its exploration rate) against.
//   non-terminal: (1 - gamma) * c + gamma * (min_a' Q(s', a') - centre)
//   terminal:     max(c, terminal_q) with terminal_is_cost_held, else terminal_q (no bootstrap)
// clamped to [lowest, highest]. c is the transition's own standardised cost; min_a' runs over
// the actions next_state allows. The centre and the clamp range belong to a batch (NfqConfig
// says why each exists); TargetFrame carries them from the batch to every target.
#pragma once

#include <limits>

#include "core/learning/nfq_trainer.h"

namespace plugtherm::learning {

struct TargetFrame {
  float centre = 0;  // subtracted from the bootstrap (0 without center_targets)
  float lowest = -std::numeric_limits<float>::infinity();
  float highest = std::numeric_limits<float>::infinity();
};

// The clamp range of a batch whose costs span [min_cost, max_cost] (centre 0): the range a
// normalised return can take, widened by its own width when targets are centred, since a
// centred target is the true one shifted by a constant no larger than that range.
TargetFrame TargetRange(const NfqConfig& config, float min_cost, float max_cost);

// The target of one transition; next_min = min_a' Q(s', a') (ignored when terminal).
float BellmanTarget(const NfqConfig& config, const TargetFrame& frame, float cost, bool terminal, float next_min);

}  // namespace plugtherm::learning
