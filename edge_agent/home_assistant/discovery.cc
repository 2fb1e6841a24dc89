#include "edge_agent/home_assistant/discovery.h"

#include <nlohmann/json.hpp>

#include "core/util/zone_id.h"

namespace plugtherm::edge {

HaTopics::HaTopics(const std::string& base)
    : availability(base + "/availability"),
      state(base + "/state"),
      mode(base + "/mode"),
      mode_set(base + "/mode/set"),
      target(base + "/target_c"),
      target_set(base + "/target_c/set"),
      current_c(base + "/current_c"),
      current_rh(base + "/current_rh"),
      preset(base + "/preset"),
      preset_set(base + "/preset/set"),
      action(base + "/action") {}

std::string EntityIdSlug(const std::string& text) {
  std::string slug;
  for (char c : text) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool keep = (l >= 'a' && l <= 'z') || (l >= '0' && l <= '9');
    if (keep) slug += l;
    else if (!slug.empty() && slug.back() != '_') slug += '_';
  }
  while (!slug.empty() && slug.back() == '_') slug.pop_back();
  return slug;
}

namespace {

// The device's node id in discovery topics, unique ids and identifiers.
std::string NodeId(const std::string& zone_id) { return "plugtherm_" + ZoneIdToken(zone_id); }

nlohmann::json Device(const std::string& zone_id, const HomeAssistantConfig& ha, const std::string& sw_version) {
  return {{"identifiers", {NodeId(zone_id)}},
          {"name", ha.name.empty() ? "plugtherm " + zone_id : ha.name},
          {"manufacturer", "plugtherm"},
          {"model", "learning thermostat (edge agent)"},
          {"sw_version", sw_version}};
}

// The keys every entity of the device shares.
nlohmann::json Entity(const std::string& zone_id, const HaTopics& t, const HomeAssistantConfig& ha,
                      const std::string& sw_version, const std::string& component, const std::string& object,
                      const std::string& name) {
  const std::string id = NodeId(zone_id) + "_" + object;
  return {{"name", name},
          {"unique_id", id},
          // Home Assistant 2025.10 replaced object_id with this (object_id is refused from 2026.4);
          // it is only the first choice of entity id, which Home Assistant suffixes if taken.
          {"default_entity_id", component + "." + EntityIdSlug(id)},
          {"device", Device(zone_id, ha, sw_version)},
          {"availability_topic", t.availability},
          {"payload_available", "online"},
          {"payload_not_available", "offline"}};
}

std::string ConfigTopic(const HomeAssistantConfig& ha, const char* component, const std::string& zone_id, const std::string& object) {
  return ha.discovery_prefix + "/" + component + "/" + NodeId(zone_id) + "/" + object + "/config";
}

}  // namespace

std::vector<MqttMessage> DiscoveryMessages(const std::string& zone_id, const HaTopics& t, const HomeAssistantConfig& ha,
                                           const control::SetpointBounds& bounds, const std::string& sw_version) {
  std::vector<MqttMessage> out;
  nlohmann::json climate = Entity(zone_id, t, ha, sw_version, "climate", "thermostat", "Thermostat");
  nlohmann::json presets = nlohmann::json::array();
  for (const Preset& p : ha.presets) presets.push_back(p.name);
  climate.update({{"mode_state_topic", t.mode},
                  {"mode_command_topic", t.mode_set},
                  {"modes", {"off", "auto"}},
                  {"temperature_state_topic", t.target},
                  {"temperature_command_topic", t.target_set},
                  {"current_temperature_topic", t.current_c},
                  {"current_humidity_topic", t.current_rh},
                  {"preset_mode_state_topic", t.preset},
                  {"preset_mode_command_topic", t.preset_set},
                  {"preset_modes", presets},
                  {"action_topic", t.action},
                  {"min_temp", bounds.min_c},
                  {"max_temp", bounds.max_c},
                  {"temp_step", 0.5},
                  {"precision", 0.1},
                  {"temperature_unit", "C"},
                  {"optimistic", false},
                  {"qos", 1}});
  out.push_back({ConfigTopic(ha, "climate", zone_id, "thermostat"), climate.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)});

  struct SensorSpec {
    const char* component;
    const char* object;
    const char* name;
    const char* field;
    nlohmann::json extra;
  };
  const SensorSpec sensors[] = {
      {"sensor", "pmv", "PMV", "pmv", {{"state_class", "measurement"}, {"suggested_display_precision", 2}}},
      {"sensor", "setpoint_source", "Set-point source", "source", {}},
      // What it learnt from the manual changes: the PMV the occupants feel neutral at.
      {"sensor", "learnt_preference", "Learnt preference (PMV)", "learnt_preference",
       {{"state_class", "measurement"}, {"suggested_display_precision", 1}}},
      {"sensor", "epsilon", "Exploration rate", "epsilon", {{"state_class", "measurement"}, {"entity_category", "diagnostic"}}},
      {"sensor", "model_version", "Model version", "model_version", {{"entity_category", "diagnostic"}}},
      {"sensor", "last_retrain", "Last retrain", "last_retrain_time_s", {{"entity_category", "diagnostic"}}},
      {"binary_sensor", "trainer_reachable", "Trainer reachable", "trainer_reachable",
       {{"device_class", "connectivity"}, {"entity_category", "diagnostic"}, {"payload_on", "true"}, {"payload_off", "false"}}},
      {"binary_sensor", "holding", "Holding (readings missing)", "holding",
       {{"device_class", "problem"}, {"payload_on", "true"}, {"payload_off", "false"}}},
  };
  for (const SensorSpec& s : sensors) {
    nlohmann::json e = Entity(zone_id, t, ha, sw_version, s.component, s.object, s.name);
    const bool binary = std::string(s.component) == "binary_sensor";
    // Booleans rendered as the payload_on/payload_off strings; numbers and text as they are.
    e["value_template"] = binary ? std::string("{{ 'true' if value_json.") + s.field + " else 'false' }}"
                                 : std::string("{{ value_json.") + s.field + " }}";
    e["state_topic"] = t.state;
    if (s.extra.is_object()) e.update(s.extra);
    out.push_back({ConfigTopic(ha, s.component, zone_id, s.object), e.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)});
  }
  return out;
}

}  // namespace plugtherm::edge
