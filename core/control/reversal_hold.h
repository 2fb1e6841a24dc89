// The reversal hold (ControllerConfig::reversal_hold_periods): after the set-point reversed
// (a move against the one before it), the move that would reverse it again is forbidden until
// reversal_hold_periods after that reversal; the guard, acting past the comfort limit, is not
// held, nor anything within the guard band (the selector, PolicyActions). One reversal is always free, so a morning's warm-up and an afternoon's cool-down go
// through; only a run of them, a unit swapping sides step after step, is slowed.
// What it needs of the book is folded in one transition at a time (the cycle keeps it as it
// appends, and replays the book at start), so a restart holds the same and a step costs O(1).
#pragma once

#include <limits>

#include "core/control/controller_config.h"
#include "core/control/transition.h"

namespace plugtherm::control {

struct MoveMemory {
  Action last = Action::kKeep;  // the newest move
  LocalSeconds last_reversal = std::numeric_limits<LocalSeconds>::min();
};

// Folds t in: a move of the policy's or the guard's; keeps and manual changes leave it as it was.
void RememberMove(MoveMemory& memory, const Transition& t);

struct ReversalHold {
  LocalSeconds until = std::numeric_limits<LocalSeconds>::min();  // no hold
  Action away = Action::kKeep;  // the move forbidden before `until`
};

ReversalHold ReversalHoldAt(const ControllerConfig& config, const MoveMemory& memory, LocalSeconds now);

}  // namespace plugtherm::control
