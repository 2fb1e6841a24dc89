// The loop every simulation in zone_sim runs (a season of ISO 13790 zones, the toy zone): a range
// of steps over a set of zones, on one thread or several.
//
// At each step a zone first decides (its controller sees the zone as measured) and then advances
// (the command is applied and the step scored). On one thread every zone decides before any zone
// advances, so controllers in other processes decide all zones of a step at once.
//
// On several threads each thread steps a fixed, contiguous block of zones. Zones that exchange
// something every step (heat through shared walls) run in lockstep: no zone starts step s + 1
// before every zone has advanced through step s (a barrier per step), so what a zone reads of its
// neighbours at step s is their state after step s - 1, whichever thread holds them. Zones that
// exchange nothing run the whole range independently. A zone's work never depends on the thread
// that does it, so results are identical for any thread count, as long as each zone touches only
// its own state (and, in lockstep, reads its neighbours' state only as of the previous step).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/util/status.h"

namespace plugtherm::sim::experiment {

// The zones as the loop drives them. Called for different zones from different threads at once.
class SteppedZones {
 public:
  virtual ~SteppedZones() = default;
  virtual void Decide(size_t zone, int64_t step) = 0;
  // An error stops the loop at the end of this step.
  virtual Status Advance(size_t zone, int64_t step) = 0;
};

struct LoopRange {
  size_t zones = 1;
  int64_t begin = 0, end = 0;  // steps [begin, end)
  int threads = 1;             // at most one per zone is used
  bool lockstep = true;        // zones exchange state every step
};

// Steps every zone through the range; the error of the lowest zone at the first failing step,
// else Ok.
Status RunSteps(const LoopRange& range, SteppedZones& zones);

}  // namespace plugtherm::sim::experiment
