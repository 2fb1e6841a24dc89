#include "edge_agent/home_assistant/commands.h"

#include <gtest/gtest.h>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

namespace plugtherm::edge {
namespace {

TEST(HaCommands, ModesTemperaturesAndPresetsAreChecked) {
  EXPECT_EQ(*ParseMode("off"), HvacMode::kOff);
  EXPECT_EQ(*ParseMode("auto"), HvacMode::kAuto);
  EXPECT_FALSE(ParseMode("heat").ok());
  const control::SetpointBounds bounds{20, 27};
  EXPECT_EQ(*ParseTargetTemperature("21.5", bounds), 21.5);
  for (const char* bad : {"nan", "NaN", "", "hot", "19.5", "27.5", "1e400", "{\"t\": 21}"})
    EXPECT_FALSE(ParseTargetTemperature(bad, bounds).ok()) << bad;
  const std::vector<Preset> presets{{"comfort", 0.2}, {"eco", 0.8}};
  EXPECT_EQ(ParsePreset("eco", presets, 0.4)->tradeoff, 0.8);
  EXPECT_EQ(ParsePreset("none", presets, 0.4)->tradeoff, 0.4);  // Home Assistant's own: the configured trade-off
  EXPECT_FALSE(ParsePreset("None", presets, 0.4).ok());
  EXPECT_FALSE(ParsePreset("turbo", presets, 0.4).ok());
}

TEST(HaCommands, AManualTargetEndsAfterItsHoursOrAtTheNextOccupiedPeriod) {
  control::ControllerConfig c;
  c.occupancy = control::WeekSchedule::EveryDay(7, 22);
  const LocalSeconds evening = FromCivil(2026, 12, 16, 20, 30);
  EXPECT_EQ(ManualTargetEnd(evening, 2, c), evening + 7200);
  EXPECT_EQ(ManualTargetEnd(evening, 24, c), FromCivil(2026, 12, 17, 7, 0));
  const LocalSeconds night = FromCivil(2026, 12, 16, 3, 10);
  EXPECT_EQ(ManualTargetEnd(night, 8, c), FromCivil(2026, 12, 16, 7, 0));
}

TEST(HaDiscovery, EntityIdsAreWhatHomeAssistantAccepts) {
  EXPECT_EQ(EntityIdSlug("plugtherm_Office-2__14_pmv"), "plugtherm_office_2_14_pmv");
  EXPECT_EQ(EntityIdSlug("_a--b_"), "a_b");
}

TEST(HaDiscovery, EveryEntityIsUniqueAndTwoZonesNeverShareOne) {
  HomeAssistantConfig ha;
  std::set<std::string> ids, topics;
  size_t count = 0;
  for (const char* zone : {"a.b", "a_b"}) {
    const auto messages = DiscoveryMessages(zone, HaTopics(std::string("plugtherm/") + zone), ha, {20, 27}, "0.1.0");
    for (const MqttMessage& m : messages) {
      const nlohmann::json j = nlohmann::json::parse(m.payload);
      ids.insert(j["unique_id"].get<std::string>());
      topics.insert(m.topic);
      EXPECT_EQ(j["availability_topic"], std::string("plugtherm/") + zone + "/availability");
      EXPECT_FALSE(j.contains("object_id")) << m.topic;  // retired by Home Assistant 2026.4
      const std::string entity = j["default_entity_id"];
      EXPECT_EQ(entity.substr(0, entity.find('.')), m.topic.substr(14, m.topic.find('/', 14) - 14)) << m.topic;
    }
    count += messages.size();
  }
  EXPECT_EQ(ids.size(), count);
  EXPECT_EQ(topics.size(), count);
  EXPECT_TRUE(topics.count("homeassistant/climate/plugtherm_a__b/thermostat/config"));
  EXPECT_TRUE(topics.count("homeassistant/climate/plugtherm_a_b/thermostat/config"));
}

// Every key of every discovery payload is one Home Assistant's MQTT schemas know (their key
// names, from homeassistant/components/mqtt: climate.py's platform schema, sensor.py's and
// binary_sensor.py's, and the entity keys every platform shares): the discovery schema drops
// any other key silently (vol.REMOVE_EXTRA), so a misspelt one would be lost without a word.
TEST(HaDiscovery, EveryKeyIsOneHomeAssistantsSchemaKnows) {
  const std::set<std::string> shared = {"name", "unique_id", "default_entity_id", "device", "availability_topic",
                                        "payload_available", "payload_not_available", "entity_category", "icon", "qos",
                                        "json_attributes_topic", "enabled_by_default", "encoding"};
  const std::map<std::string, std::set<std::string>> platform = {
      {"climate",
       {"mode_state_topic", "mode_command_topic", "modes", "temperature_state_topic", "temperature_command_topic",
        "current_temperature_topic", "current_humidity_topic", "preset_mode_state_topic", "preset_mode_command_topic",
        "preset_modes", "action_topic", "min_temp", "max_temp", "temp_step", "precision", "temperature_unit", "optimistic",
        "retain"}},
      {"sensor", {"state_topic", "value_template", "unit_of_measurement", "device_class", "state_class",
                  "suggested_display_precision", "force_update", "expire_after"}},
      {"binary_sensor", {"state_topic", "value_template", "payload_on", "payload_off", "device_class", "force_update",
                         "expire_after", "off_delay"}},
  };
  const auto messages = DiscoveryMessages("office-2.14", HaTopics("plugtherm/office-2.14"), HomeAssistantConfig{}, {20, 27}, "0.1.0");
  ASSERT_FALSE(messages.empty());
  for (const MqttMessage& m : messages) {
    const std::string component = m.topic.substr(14, m.topic.find('/', 14) - 14);
    ASSERT_TRUE(platform.count(component)) << m.topic;
    const nlohmann::json payload = nlohmann::json::parse(m.payload);
    for (const auto& [key, value] : payload.items())
      EXPECT_TRUE(shared.count(key) || platform.at(component).count(key)) << m.topic << ": " << key;
  }
}

}  // namespace
}  // namespace plugtherm::edge
