// plugtherm-edge's configuration: a TOML file (deploy/config/edge.example.toml documents every
// key), then command-line flags on top. A bad key or value is an error naming the file and key.
#pragma once

#include <string>

#include "core/control/controller_config.h"
#include "core/util/status.h"

namespace plugtherm::edge {

enum class TrainerMode { kEmbedded, kRemote };

struct AgentConfig {
  std::string zone_id;
  int domain_id = 0;
  std::string profile_file;       // Fast DDS XML profile; empty: loopback default
  std::string state_dir = ".";    // book.sqlite and models.sqlite live here
  TrainerMode trainer = TrainerMode::kEmbedded;
  double remote_timeout_s = 10;   // then the embedded trainer retrains instead
  bool lockstep = false;          // simulated time: the clock follows ZoneState.time_s
  int stale_periods = 3;          // no reading for this many periods: hold and flag it
  bool exit_with_parent = false;  // stop when the process that started us is gone (co-simulation)
  // The product's learning controller unless the file's `controller` key names another.
  control::ControllerConfig controller = control::PresetConfig(control::ControllerVariant::kNfq);
};

// Reads `path` into `config` (keys not in the file keep their values).
Status LoadAgentConfig(const std::string& path, AgentConfig& config);
Status ValidateAgentConfig(const AgentConfig& config);

}  // namespace plugtherm::edge
