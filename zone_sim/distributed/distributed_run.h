// A season with each zone's learning controller in its own edge agent process and a trainer,
// over DDS, in lockstep (DESIGN.md section 3): the in-process season loop of
// zone_sim/experiment/season_run.h with the controllers behind a CosimLink. The layer above the
// simulator that links Fast DDS; `plugtherm-sim run --distributed` picks it.
#pragma once

#include "zone_sim/distributed/cosim_link.h"
#include "zone_sim/experiment/season_run.h"

namespace plugtherm::sim::distributed {

// Only the learning controller (nfq, nfq-paper) runs this way. Every option is checked before a
// process starts. The result also holds the set-point misses and the restarts, and its
// wall_seconds include starting the processes.
Result<experiment::RunResult> RunDistributedSeason(const experiment::RunOptions& options, const CosimOptions& cosim);

}  // namespace plugtherm::sim::distributed
