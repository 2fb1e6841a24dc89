#include "edge_agent/home_assistant/commands.h"

#include <cmath>
#include <fmt/format.h>

#include "core/util/range_check.h"
#include "edge_agent/sources/reading_source.h"

namespace plugtherm::edge {

const char* ToString(HvacMode m) { return m == HvacMode::kOff ? "off" : "auto"; }

Result<HvacMode> ParseMode(const std::string& payload) {
  if (payload == "auto") return HvacMode::kAuto;
  if (payload == "off") return HvacMode::kOff;
  return Status::InvalidArgument(fmt::format("mode '{}' is not 'off' or 'auto'", payload.substr(0, 64)));
}

Result<double> ParseTargetTemperature(const std::string& payload, const control::SetpointBounds& bounds) {
  auto v = NumberAtField(payload, "");
  if (!v.ok()) return Status::InvalidArgument(fmt::format("target temperature '{}': {}", payload.substr(0, 64), v.status().message()));
  // The set-point bounds' one range rule (NaN included), as for every other entry path.
  if (Status s = CheckRanges({{"target temperature", *v, bounds.min_c, bounds.max_c}}, "home assistant"); !s.ok()) return s;
  return *v;
}

Result<Preset> ParsePreset(const std::string& payload, const std::vector<Preset>& presets, double configured_tradeoff) {
  if (payload == kNoPreset) return Preset{kNoPreset, configured_tradeoff};
  for (const Preset& p : presets)
    if (p.name == payload) return p;
  return Status::InvalidArgument(fmt::format("unknown preset '{}'", payload.substr(0, 64)));
}

}  // namespace plugtherm::edge
