// plugtherm-edge's TOML: any input is loaded or refused by name, and what loads and validates
// holds to every rule ValidateAgentConfig states (zone id, ranges, the controller's).
#include "edge_agent/agent_config.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plugtherm;
  edge::AgentConfig config;
  if (!edge::LoadAgentConfig(fuzz::WriteInput(data, size, ".toml"), config).ok()) return 0;
  if (!edge::ValidateAgentConfig(config).ok()) return 0;
  fuzz::Require(config.remote_timeout_s > 0 && std::isfinite(config.remote_timeout_s), "finite positive timeout");
  fuzz::Require(config.controller.period_s >= 1, "positive period");
  fuzz::Require(config.controller.occupancy.OccupiedHoursPerWeek() > 0, "an occupied hour");
  fuzz::Require(!config.zone_id.empty() && config.zone_id.size() <= 64, "zone id length");
  return 0;
}
