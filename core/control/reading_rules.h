// The plausibility rule of each sensor reading, one place for every way a reading enters: the
// decision cycle's input check, the edge agent's sensor sources (IIO, MQTT) and their config.
// A reading outside its range (or NaN/inf) is a broken or misread sensor, never a fact to learn.
#pragma once

#include <optional>
#include <string_view>

#include "core/util/status.h"

namespace plugtherm::control {

enum class Reading { kOutdoorC, kSolarWm2, kIndoorRhPct, kIndoorC, kMeanRadiantC, kEnergyKwh };
inline constexpr int kReadingCount = 6;

struct ReadingRule {
  const char* name;  // as in config keys, messages and ZoneState fields
  double lo, hi;     // plausible range, inclusive
};

const ReadingRule& RuleFor(Reading r);
// "indoor_c" -> kIndoorC; nothing for an unknown name.
std::optional<Reading> ParseReading(std::string_view name);
// Ok, or "implausible reading: <name> = <value> outside <lo>..<hi>" (the one range rule,
// util/range_check.h: NaN and inf are outside too).
Status CheckReading(Reading r, double value);

}  // namespace plugtherm::control
