#include "edge_agent/agent_config.h"

#include <fmt/format.h>

#include "core/control/controller_config_keys.h"

namespace plugtherm::edge {

Status LoadAgentConfig(const std::string& path, AgentConfig& c) {
  auto t = ParseTomlFile(path);
  if (!t.ok()) return t.status();
  TomlKeys k(*t, path);
  std::string trainer = c.trainer == TrainerMode::kRemote ? "remote" : "embedded";
  k.Get("zone_id", c.zone_id);
  k.Get("domain_id", c.domain_id);
  k.Get("profile_file", c.profile_file);
  k.Get("state_dir", c.state_dir);
  k.Get("trainer", trainer);
  k.Get("remote_timeout_s", c.remote_timeout_s);
  k.Get("lockstep", c.lockstep);
  k.Get("stale_periods", c.stale_periods);
  control::ReadControllerKeys(k, c.controller);
  if (Status s = k.Finish(); !s.ok()) return s;
  if (trainer == "remote") c.trainer = TrainerMode::kRemote;
  else if (trainer == "embedded") c.trainer = TrainerMode::kEmbedded;
  else return Status::InvalidArgument(fmt::format("{}: key 'trainer' must be 'embedded' or 'remote', not '{}'", path, trainer));
  return Status::Ok();
}

Status ValidateAgentConfig(const AgentConfig& c) {
  if (c.zone_id.empty()) return Status::InvalidArgument("edge: zone_id is required");
  if (c.domain_id < 0 || c.domain_id > 232) return Status::InvalidArgument(fmt::format("edge: domain_id {} outside 0..232", c.domain_id));
  if (!(c.controller.tradeoff >= 0 && c.controller.tradeoff <= 1))
    return Status::InvalidArgument(fmt::format("edge: tradeoff {} outside 0..1", c.controller.tradeoff));
  if (!(c.controller.bounds.min_c < c.controller.bounds.max_c))
    return Status::InvalidArgument("edge: setpoint_min_c must be below setpoint_max_c");
  if (c.stale_periods < 1) return Status::InvalidArgument("edge: stale_periods must be at least 1");
  if (!(c.remote_timeout_s > 0)) return Status::InvalidArgument("edge: remote_timeout_s must be positive");
  return Status::Ok();
}

}  // namespace plugtherm::edge
