// Home Assistant over MQTT: the agent's topics and its discovery messages, so the thermostat
// appears in Home Assistant with no YAML (https://www.home-assistant.io/integrations/mqtt/
// "MQTT Discovery", and the MQTT climate and sensor platforms).
//
// Topics under base = "plugtherm/<zone_id>" (configurable):
//   base/availability   "online" / "offline" (retained; "offline" is the agent's last will)
//   base/state          retained JSON after every decision: indoor_c, indoor_rh_pct, pmv,
//                       setpoint_c, source, mode, preset, learnt_preference, epsilon, model_version,
//                       last_retrain_time_s, trainer_reachable, holding, hold_reason,
//                       rejected_readings, rejected_commands, manual_until_s
//   base/mode, base/target_c, base/current_c, base/current_rh, base/preset  (retained, plain)
//   base/action         what the device is doing: heating, cooling, idle or off (retained)
//   base/mode/set, base/target_c/set, base/preset/set                     (commands in)
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/control/rules.h"

namespace plugtherm::edge {

struct Preset {
  std::string name;  // shown in Home Assistant; never "none" (Home Assistant's own)
  double tradeoff = 0.5;
};

struct HomeAssistantConfig {
  bool discovery = true;
  std::string discovery_prefix = "homeassistant";
  std::string name;  // the device's name in Home Assistant; empty: "plugtherm <zone_id>"
  std::vector<Preset> presets = {{"comfort", 0.2}, {"balanced", 0.5}, {"eco", 0.8}};
  double manual_hold_hours = 4;  // a manual target lasts this long, or until the next occupied period
};

struct HaTopics {
  explicit HaTopics(const std::string& base);
  std::string availability, state, mode, mode_set, target, target_set, current_c, current_rh, preset, preset_set,
      action;
};

struct MqttMessage {
  std::string topic, payload;
};

// An entity id's object part as Home Assistant accepts it: [a-z0-9_], no '_' doubled, first or
// last. Lossy, which is why it is only a default_entity_id; unique ids keep ZoneIdToken's form.
std::string EntityIdSlug(const std::string& text);

// Retained discovery configs: one climate entity and sensors for PMV, set-point source, learnt
// preference, epsilon, model version, last retrain, trainer reachable and holding.
std::vector<MqttMessage> DiscoveryMessages(const std::string& zone_id, const HaTopics& topics,
                                           const HomeAssistantConfig& ha, const control::SetpointBounds& bounds,
                                           const std::string& sw_version);

}  // namespace plugtherm::edge
