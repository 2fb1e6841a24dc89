#include "core/control/reversal_hold.h"

namespace plugtherm::control {

void RememberMove(MoveMemory& memory, const Transition& t) {
  if (t.manual || t.action == Action::kKeep) return;
  if (memory.last != Action::kKeep && t.action != memory.last) memory.last_reversal = t.step_time;
  memory.last = t.action;
}

ReversalHold ReversalHoldAt(const ControllerConfig& config, const MoveMemory& memory, LocalSeconds now) {
  ReversalHold hold;
  if (config.reversal_hold_periods <= 0 || memory.last_reversal == std::numeric_limits<LocalSeconds>::min())
    return hold;
  const LocalSeconds until =
      memory.last_reversal + static_cast<int64_t>(config.reversal_hold_periods) * config.period_s;
  if (until <= now) return hold;
  hold.until = until;
  hold.away = memory.last == Action::kIncrease ? Action::kDecrease : Action::kIncrease;
  return hold;
}

}  // namespace plugtherm::control
