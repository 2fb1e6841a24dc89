#include "zone_sim/experiment/season_loop.h"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cstdint>
#include <thread>
#include <vector>

namespace plugtherm::sim::experiment {
namespace {

// One step of the zones [first, last): all decide, then all advance. The first error, else Ok.
Status StepBlock(SteppedZones& zones, size_t first, size_t last, int64_t s) {
  for (size_t i = first; i < last; ++i) zones.Decide(i, s);
  for (size_t i = first; i < last; ++i)
    if (Status st = zones.Advance(i, s); !st.ok()) return st;
  return Status::Ok();
}

// Per block, the step it failed at and the error (blocks are disjoint: no lock needed).
struct BlockOutcome {
  int64_t failed_at = INT64_MAX;
  Status status;
};

}  // namespace

Status RunSteps(const LoopRange& r, SteppedZones& zones) {
  const size_t threads = std::clamp<size_t>(static_cast<size_t>(std::max(r.threads, 1)), 1, std::max<size_t>(r.zones, 1));
  if (threads == 1) {
    for (int64_t s = r.begin; s < r.end; ++s)
      if (Status st = StepBlock(zones, 0, r.zones, s); !st.ok()) return st;
    return Status::Ok();
  }
  std::vector<BlockOutcome> outcomes(threads);
  std::atomic<bool> failed{false};
  std::barrier step_done(static_cast<std::ptrdiff_t>(threads));
  auto block = [&](size_t t) {
    const size_t first = t * r.zones / threads, last = (t + 1) * r.zones / threads;
    for (int64_t s = r.begin; s < r.end; ++s) {
      if (Status st = StepBlock(zones, first, last, s); !st.ok()) {
        outcomes[t] = {s, st};
        failed = true;
        if (!r.lockstep) return;
      }
      if (!r.lockstep) continue;
      step_done.arrive_and_wait();  // every block stops at the same step
      if (failed) return;
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 0; t < threads; ++t) pool.emplace_back(block, t);
  for (std::thread& th : pool) th.join();
  // The earliest step's error, of the lowest block at that step: as one thread would report it.
  const auto first = std::min_element(outcomes.begin(), outcomes.end(),
                                      [](const BlockOutcome& a, const BlockOutcome& b) { return a.failed_at < b.failed_at; });
  return first->status;
}

}  // namespace plugtherm::sim::experiment
