// Commands from Home Assistant, checked where they enter: each parser takes the raw payload
// and gives the value or an error naming what was wrong (the agent logs it, counts it and keeps
// its last good state). Temperatures go through the same bounds as every set-point.
#pragma once

#include <string>
#include <vector>

#include "core/control/controller_config.h"
#include "core/control/manual_hold.h"
#include "core/util/status.h"
#include "edge_agent/home_assistant/discovery.h"

namespace plugtherm::edge {

enum class HvacMode { kAuto, kOff };
const char* ToString(HvacMode m);

Result<HvacMode> ParseMode(const std::string& payload);
// A number ("21.5", or a JSON number) within the set-point bounds.
Result<double> ParseTargetTemperature(const std::string& payload, const control::SetpointBounds& bounds);
// Home Assistant's "no preset", which its preset list always offers and sends when picked.
inline constexpr char kNoPreset[] = "none";
// One of the configured presets, by name; or kNoPreset, which gives `configured_tradeoff` (the
// controller's own, from the TOML).
Result<Preset> ParsePreset(const std::string& payload, const std::vector<Preset>& presets, double configured_tradeoff);

// A manual target's end: control::ManualTargetEnd (core/control/manual_hold.h).
using control::ManualTargetEnd;

}  // namespace plugtherm::edge
