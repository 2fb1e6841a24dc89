#include "zone_sim/experiment/season_loop.h"

namespace plugtherm::experiment {

Status RunSteps(const LoopRange& range, SteppedZones& zones) {
  for (int64_t s = range.begin; s < range.end; ++s) {
    for (size_t i = 0; i < range.zones; ++i) zones.Decide(i, s);
    for (size_t i = 0; i < range.zones; ++i)
      if (Status st = zones.Advance(i, s); !st.ok()) return st;
  }
  return Status::Ok();
}

}  // namespace plugtherm::experiment
