// Which trainer serves which zone when a building has several (issue 24, DESIGN.md section 2):
// the stated rule that every trainer applies alike, so they agree without talking. A zone goes to
// the live trainer whose id scores highest for it (rendezvous hashing, FNV-1a of "id/zone" mixed
// by splitmix64). Zones spread evenly, the answer does not depend on the order the ids come in,
// and when a trainer leaves only its own zones move (each to whichever survivor scores next);
// when it comes back it gets exactly those zones again.
#pragma once

#include <string>
#include <vector>

#include "core/util/status.h"

namespace plugtherm::trainer {

// A trainer id follows the zone-id rule (core/util/zone_id.h): it goes into the participant
// name "plugtherm-trainer/<id>" (kTrainerPeerPrefix) and into logs and file names.
Status ValidateTrainerId(const std::string& id);

inline constexpr const char* kTrainerPeerPrefix = "plugtherm-trainer/";

// The id among `trainers` (not empty) that serves `zone`.
const std::string& OwnerOf(const std::string& zone, const std::vector<std::string>& trainers);

}  // namespace plugtherm::trainer
