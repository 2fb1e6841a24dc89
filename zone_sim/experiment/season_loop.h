// The loop every simulation in zone_sim runs (a season of ISO 13790 zones, the toy zone): a range
// of steps over a set of zones. At each step each zone first decides (its controller sees the
// zone as measured) and then advances (the command is applied and the step scored); every zone
// decides before any zone advances, so controllers in other processes decide all zones at once.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/util/status.h"

namespace plugtherm::experiment {

// The zones as the loop drives them.
class SteppedZones {
 public:
  virtual ~SteppedZones() = default;
  virtual void Decide(size_t zone, int64_t step) = 0;
  // An error stops the loop after this step.
  virtual Status Advance(size_t zone, int64_t step) = 0;
};

struct LoopRange {
  size_t zones = 1;
  int64_t begin = 0, end = 0;  // steps [begin, end)
};

// Steps every zone through the range; the first error, else Ok.
Status RunSteps(const LoopRange& range, SteppedZones& zones);

}  // namespace plugtherm::experiment
