#include "core/control/reading_rules.h"

#include "core/util/range_check.h"

namespace plugtherm::control {
namespace {

// Indexed by Reading. Ranges: the outdoor records of the inhabited world, a clear-sky maximum
// of global horizontal irradiance with margin, a room a person may be in.
constexpr ReadingRule kRules[kReadingCount] = {
    {"outdoor_c", -70, 60},    {"solar_w_m2", 0, 1500},      {"indoor_rh_pct", 0, 100},
    {"indoor_c", -20, 60},     {"mean_radiant_c", -20, 80},  {"energy_kwh", 0, 1e3},
};

}  // namespace

const ReadingRule& RuleFor(Reading r) { return kRules[static_cast<int>(r)]; }

std::optional<Reading> ParseReading(std::string_view name) {
  for (int i = 0; i < kReadingCount; ++i)
    if (name == kRules[i].name) return static_cast<Reading>(i);
  return std::nullopt;
}

Status CheckReading(Reading r, double value) {
  const ReadingRule& rule = RuleFor(r);
  return CheckRanges({{rule.name, value, rule.lo, rule.hi}}, "implausible reading");
}

}  // namespace plugtherm::control
