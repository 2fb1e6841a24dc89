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

// A file of controller keys only: parse, read, refuse unknown keys and invalid values.
Status LoadControllerConfig(const std::string& path, ControllerConfig& config);

// The variant's preset with the keys of `path` (if not empty) on top; an error if the file's
// `controller` key names another variant.
Result<ControllerConfig> ControllerConfigFor(ControllerVariant variant, const std::string& path);

}  // namespace plugtherm::control
