// The controller's settings as TOML keys, shared by plugtherm-edge's configuration file and
// plugtherm-sim's --controller-config (deploy/config/edge.example.toml lists every key).
#pragma once

#include <string>

#include "core/control/controller_config.h"
#include "core/util/toml_keys.h"

namespace plugtherm::control {

// Reads every controller key present in `keys` into `config`; keys absent keep their values.
// Errors (a wrong type, an unknown action encoding) are kept in `keys` for Finish() to return.
void ReadControllerKeys(TomlKeys& keys, ControllerConfig& config);

// A week's occupancy from `text_key` (WeekSchedule's text) or, every day alike, from the pair
// `from_key` (0..23) and `until_key` (from + 1..24), which come together and never with the text:
// the one rule for the controller's keys and a building's [occupancy] table. Absent: `out` stays.
void ReadWeekScheduleKeys(TomlKeys& keys, const char* text_key, const char* from_key, const char* until_key,
                          WeekSchedule& out);

// A file of controller keys only: parse, read, refuse unknown keys and invalid values.
Status LoadControllerConfig(const std::string& path, ControllerConfig& config);

// The variant's preset with the keys of `path` (if not empty) on top; an error if the file's
// `controller` key names another variant.
Result<ControllerConfig> ControllerConfigFor(ControllerVariant variant, const std::string& path);
// The same over `base` (a preset that its caller adjusted, e.g. the simulator's summer months
// from the climate), so that the file's keys still win.
Result<ControllerConfig> ControllerConfigOver(ControllerConfig base, const std::string& path);

}  // namespace plugtherm::control
