// The rule for a zone id, wherever one comes in (edge config or flag, the simulator's zones, a
// DDS sample, a dashboard filter): 1..64 characters from [A-Za-z0-9_.-], with no '_' doubled or
// beside a '.'. Zone ids go into DDS participant names and content-filter parameters (quoted),
// SQLite rows and file names, so a quote, a slash, a space or a 300-character id is refused here
// with a message, not by Fast DDS. Where a '.' cannot go (Home Assistant's discovery topics and
// ids, [a-zA-Z0-9_-]) it is written "__"; the underscore rule is what keeps that one-to-one, so
// zones "a.b" and "a_b" never share a Home Assistant device ("a__b", which would, is refused).
#pragma once

#include <string>

#include "core/util/status.h"

namespace plugtherm {

inline constexpr size_t kMaxZoneIdLength = 64;

Status ValidateZoneId(const std::string& zone_id);

// A valid zone id in [a-zA-Z0-9_-]: each '.' written "__"; distinct valid ids stay distinct.
std::string ZoneIdToken(const std::string& zone_id);

}  // namespace plugtherm
