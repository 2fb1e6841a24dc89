#include "edge_agent/agent_config.h"
#include "core/control/learning_digest.h"
#include "core/dds/dds_node.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace plugtherm::edge {
namespace {

std::string Write(const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("plugtherm_edge_cfg_" + std::to_string(getpid()) + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(AgentConfig, TheExampleLoadsAndValidates) {
  AgentConfig c;
  ASSERT_TRUE(LoadAgentConfig(PLUGTHERM_EDGE_EXAMPLE, c).ok());
  EXPECT_EQ(c.zone_id, "office-2.14");
  EXPECT_EQ(c.trainer, TrainerMode::kRemote);
  EXPECT_EQ(c.controller.bounds.max_c, 27.0);
  EXPECT_TRUE(ValidateAgentConfig(c).ok());
}

// The example documents the product's controller: loading it changes none of nfq's settings.
TEST(AgentConfig, TheExampleIsTheNfqPreset) {
  AgentConfig c;
  ASSERT_TRUE(LoadAgentConfig(PLUGTHERM_EDGE_EXAMPLE, c).ok());
  const control::ControllerConfig nfq = control::PresetConfig(control::ControllerVariant::kNfq);
  EXPECT_EQ(control::LearningConfigDigest(c.controller), control::LearningConfigDigest(nfq));
  EXPECT_EQ(c.controller.variant, nfq.variant);
  EXPECT_EQ(c.controller.exploration.sigma, nfq.exploration.sigma);
  EXPECT_EQ(c.controller.comfort_guard, nfq.comfort_guard);
  EXPECT_EQ(c.controller.guard_band, nfq.guard_band);
  EXPECT_EQ(c.controller.guard_hold_periods, nfq.guard_hold_periods);
  EXPECT_EQ(c.controller.decide_every_periods, nfq.decide_every_periods);
  EXPECT_EQ(c.controller.prior_days, nfq.prior_days);
  EXPECT_EQ(c.controller.prior_exponent, nfq.prior_exponent);
  EXPECT_EQ(c.controller.prior_is_default, nfq.prior_is_default);
  EXPECT_EQ(c.controller.switch_margin, nfq.switch_margin);
  EXPECT_EQ(c.controller.radiant_sensor, nfq.radiant_sensor);
  EXPECT_EQ(c.controller.retrain_on_terminal, nfq.retrain_on_terminal);
}

TEST(AgentConfig, NetworkShapeFromEncodingAndHiddenUnits) {
  AgentConfig c;
  ASSERT_TRUE(LoadAgentConfig(Write("action_encoding = \"action_input\"\nhidden_units = [12, 8]\n"), c).ok());
  // The default controller (nfq) adds the set-point and the hour to the 4 sensor values.
  EXPECT_EQ(c.controller.network, (learning::MlpShape{7, {12, 8}, 1}));
  c = {};
  ASSERT_TRUE(LoadAgentConfig(Write("controller = \"nfq-paper\"\naction_encoding = \"action_input\"\nhidden_units = [12, 8]\n"), c).ok());
  EXPECT_EQ(c.controller.network, (learning::MlpShape{5, {12, 8}, 1}));
  EXPECT_EQ(c.controller.variant, control::ControllerVariant::kNfqPaper);
  c = {};
  auto s = LoadAgentConfig(Write("hidden_units = [12, 0]\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'hidden_units' must be an array"), std::string::npos) << s.message();
  s = LoadAgentConfig(Write("action_encoding = \"both\"\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'action_encoding'"), std::string::npos) << s.message();
}

TEST(AgentConfig, UnknownKeyIsNamed) {
  AgentConfig c;
  auto s = LoadAgentConfig(Write("zone_id = \"a\"\ntradeof = 0.3\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("unknown key 'tradeof'"), std::string::npos) << s.message();
}

TEST(AgentConfig, WrongTypeAndBadValuesAreNamed) {
  AgentConfig c;
  auto s = LoadAgentConfig(Write("tradeoff = \"high\"\n"), c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'tradeoff' must be a number"), std::string::npos);
  c = {};
  ASSERT_TRUE(LoadAgentConfig(Write("zone_id = \"z\"\nsetpoint_min_c = 28.0\n"), c).ok());
  EXPECT_FALSE(ValidateAgentConfig(c).ok());
  c = {};
  EXPECT_FALSE(LoadAgentConfig(Write("trainer = \"cloud\"\n"), c).ok());
  EXPECT_FALSE(ValidateAgentConfig(AgentConfig{}).ok());  // no zone id
}


TEST(AgentConfig, TheHomeExampleLoadsAndValidates) {
  AgentConfig c;
  Status s = LoadAgentConfig(PLUGTHERM_EDGE_HOME_EXAMPLE, c);
  ASSERT_TRUE(s.ok()) << s.ToString();
  EXPECT_TRUE(ValidateAgentConfig(c).ok());
  EXPECT_EQ(c.home.mqtt.url, "mqtt://127.0.0.1:1883");
  ASSERT_EQ(c.home.readings.size(), 4u);
  EXPECT_EQ(c.home.setpoint_topic, "zigbee2mqtt/living_room_trv/set");
  EXPECT_TRUE(c.home.home_assistant);
  EXPECT_EQ(c.home.ha.manual_hold_hours, 3);
  ASSERT_EQ(c.home.ha.presets.size(), 3u);
  EXPECT_EQ(c.home.safety.stale_fallback_minutes, 30);
  EXPECT_EQ(c.home.safety.frost_protection_c, 7);
  EXPECT_EQ(c.home.presence.topic, "homeassistant/person/alice/state");
  EXPECT_EQ(c.home.price.topic, "homeassistant/sensor/nordpool_kwh_be_eur_3_10_021/state");
  EXPECT_EQ(c.controller.occupancy.ToString(), "mon-fri 06-09 17-23; sat-sun 08-23");
}

// Each home value is refused where it is read, naming its key.
TEST(AgentConfig, HomeValuesAreCheckedAndNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {"[mqtt]\nurl = \"tcp://x\"\n", "mqtt.url"},
      {"[mqtt]\nurl = \"mqtt://x:99999\"\n", "port must be 1..65535"},
      {"[mqtt]\nurl = \"mqtt://x\"\nbase_topic = \"a/#\"\n", "mqtt.base_topic"},
      {"[mqtt]\nurl = \"mqtt://x\"\nuser = \"a\"\n", "unknown key mqtt.user"},
      {"[readings.indoor_temp]\nsource = \"iio\"\n", "unknown reading [readings.indoor_temp]"},
      {"[readings.outdoor_c]\nsource = \"iio\"\ndevice = \"/d\"\n", "reads only indoor_c and indoor_rh_pct"},
      {"[readings.indoor_c]\nsource = \"iio\"\n", "needs device"},
      {"[readings.indoor_c]\nsource = \"serial\"\n", "source must be"},
      {"[readings.solar_w_m2]\nsource = \"constant\"\nvalue = 5000\n", "implausible reading: solar_w_m2 = 5000 outside 0..1500"},
      {"[readings.outdoor_c]\nsource = \"mqtt\"\ntopic = \"a/+\"\n", "without wildcards"},
      {"[readings.indoor_c]\nsource = \"iio\"\ndevice = \"/d\"\nmax_age_s = 0\n", "readings.indoor_c.max_age_s"},
      {"[setpoint.mqtt]\ntopic = \"t\"\npayload = \"{temp}\"\n", "unknown placeholder {temp}"},
      {"[setpoint.exec]\ncommand = [\"relay\", \"{setpoint}\"]\n", "absolute path"},
      {"[setpoint.exec]\ncommand = []\n", "non-empty array of strings"},
      {"[setpoint.exec]\ncommand = [\"/bin/relay\"]\ntimeout_s = 0\n", "setpoint.exec.timeout_s = 0 is outside 1..3600"},
      {"[home_assistant.presets]\nnone = 0.5\n", "'none' is Home Assistant's own"},
      {"[home_assistant.presets]\neco = 1.5\n", "home_assistant.presets.eco"},
      {"[home_assistant]\nmanual_hold_hours = 0\n", "home_assistant.manual_hold_hours"},
      {"[safety]\nstale_fallback_minutes = 0\n", "safety.stale_fallback_minutes = 0 is outside"},
      {"[safety]\nfrost_protection_c = 2\n", "safety.frost_protection_c = 2 is outside 5..15"},
      {"[safety]\nfrost = 7\n", "unknown key safety.frost"},
      {"[device]\nrated_power_w = 1500\n", "device.running_topic"},
      {"[device]\nrunning_topic = \"t\"\nrated_power_w = -1\n", "device.rated_power_w = -1 is outside"},
      {"[device]\nrunning_topic = \"z/#\"\n", "device.running_topic must be a topic without wildcards"},
      {"[device]\nrunning_topic = \"t\"\nchangeover = \"weekly\"\n", "device.changeover must be \"months\" or \"auto\""},
      {"[device]\nrunning_topic = \"t\"\nchangeover = \"auto\"\nchangeover_evidence_s = -1\n", "[device] changeover_evidence_s = -1 outside"},
      {"[presence]\nfield = \"occupancy\"\n", "presence.topic is required"},
      {"[presence]\ntopic = \"homeassistant/person/+/state\"\n", "presence.topic must be a topic without wildcards"},
      {"[presence]\ntopic = \"p\"\nmax_age_s = -5\n", "presence.max_age_s = -5 is outside"},
      {"[presence]\ntopic = \"p\"\nwho = \"alice\"\n", "unknown key presence.who"},
      {"[price]\nfield = \"state\"\n", "price.topic is required"},
      {"[price]\ntopic = \"nordpool/#\"\n", "price.topic must be a topic without wildcards"},
      {"[price]\ntopic = \"p\"\nmax_age_s = -1\n", "price.max_age_s = -1 is outside"},
  };
  for (const auto& [text, expected] : cases) {
    AgentConfig c;
    Status s = LoadAgentConfig(Write(text), c);
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.message().find(expected), std::string::npos) << text << " -> " << s.message();
  }
  AgentConfig c;
  ASSERT_TRUE(LoadAgentConfig(Write("zone_id = \"z\"\n[home_assistant]\n"), c).ok());
  Status s = ValidateAgentConfig(c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("[home_assistant] needs [mqtt] url"), std::string::npos) << s.message();
}

// The broker's secrets and TLS files: a password or key others can read is refused, TLS files
// need an mqtts:// url, a client certificate needs its key.
TEST(AgentConfig, MqttSecretsAndTlsFilesAreChecked) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_secret_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string secret = (dir / "secret").string(), ca = (dir / "ca.crt").string();
  std::ofstream(secret) << "hunter2\n";
  std::ofstream(ca) << "not checked here\n";
  namespace fs = std::filesystem;
  fs::permissions(secret, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  const std::pair<std::string, std::string> cases[] = {
      {"[mqtt]\nurl = \"mqtt://x\"\npassword_file = \"" + secret + "\"\n", "has mode 0644, which lets others read it"},
      {"[mqtt]\nurl = \"mqtts://x\"\ncert_file = \"" + ca + "\"\nkey_file = \"" + secret + "\"\n", "key mqtt.key_file"},
      {"[mqtt]\nurl = \"mqtt://x\"\nca_file = \"" + ca + "\"\n", "need an mqtts:// url"},
      {"[mqtt]\nurl = \"mqtts://x\"\ncert_file = \"" + ca + "\"\n", "go together"},
      {"[mqtt]\nurl = \"mqtts://x\"\nca_file = \"" + dir.string() + "\"\n", "is not a file"},
  };
  for (const auto& [text, expected] : cases) {
    AgentConfig c;
    Status s = LoadAgentConfig(Write(text), c);
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.message().find(expected), std::string::npos) << text << " -> " << s.message();
  }
  fs::permissions(secret, fs::perms::owner_read | fs::perms::group_read);  // 0440: the agent's group may read it
  AgentConfig c;
  EXPECT_TRUE(LoadAgentConfig(Write("[mqtt]\nurl = \"mqtts://x\"\nca_file = \"" + ca + "\"\npassword_file = \"" + secret + "\"\n"), c).ok());
  EXPECT_EQ(c.home.mqtt.ca_file, ca);
  fs::remove_all(dir);
}

// One rule per value: what the file says and what a flag sets (main.cc writes flags into the
// same struct) both pass ValidateAgentConfig, which names the key.
Status LoadAndValidate(const std::string& text) {
  AgentConfig c;
  if (Status s = LoadAgentConfig(Write(text + "\n"), c); !s.ok()) return s;
  return ValidateAgentConfig(c);
}

TEST(AgentConfig, EveryBadValueIsRefusedByName) {
  const std::string zone = "zone_id = \"z1\"\n";
  const struct { std::string toml; const char* named; } cases[] = {
      {zone + "period_s = 0", "period_s"},
      {zone + "period_s = -600", "period_s"},
      {zone + "comfort_limit = -0.5", "comfort_limit"},
      {zone + "summer_first_month = 13", "summer_first_month"},
      {zone + "occupied_from_hour = 25", "occupied_from_hour"},
      {zone + "occupied_from_hour = 20\noccupied_until_hour = 10", "occupied_until_hour"},
      {zone + "initial_setpoint_c = 40.0", "initial_setpoint_c"},
      {zone + "remote_timeout_s = inf", "remote_timeout_s"},
      {zone + "remote_timeout_s = nan", "remote_timeout_s"},
      {zone + "tradeoff = nan", "tradeoff"},
      {zone + "seed = -1", "seed"},
      {zone + "stale_periods = 0", "stale_periods"},
      {zone + "dds_link = \"wlan\"", "dds_link 'wlan' is not a link (one of: loopback, lan, wifi)"},
      {zone + "nfq_epochs = 2.5", "nfq_epochs"},
      {zone + "security_dir = \"/nonexistent/plugtherm-security\"", "security_dir"},
      {"zone_id = \"a'b\"", "zone_id"},
      {"zone_id = \"" + std::string(300, 'z') + "\"", "zone_id of 300 characters"},
  };
  for (const auto& c : cases) {
    Status s = LoadAndValidate(c.toml);
    ASSERT_FALSE(s.ok()) << c.toml;
    EXPECT_NE(s.message().find(c.named), std::string::npos) << c.toml << ": " << s.message();
  }
  EXPECT_TRUE(LoadAndValidate(zone).ok());
  EXPECT_TRUE(LoadAndValidate(zone + "dds_link = \"wifi\"").ok());
}

TEST(AgentConfig, FlagValuesPassTheSameRule) {
  AgentConfig c;
  c.zone_id = "z1";
  ASSERT_TRUE(ValidateAgentConfig(c).ok());
  AgentConfig bad = c;
  bad.controller.tradeoff = std::nan("");
  EXPECT_NE(ValidateAgentConfig(bad).message().find("tradeoff"), std::string::npos);
  bad = c;
  bad.remote_timeout_s = INFINITY;
  EXPECT_NE(ValidateAgentConfig(bad).message().find("remote_timeout_s"), std::string::npos);
  bad = c;
  bad.zone_id = std::string(300, 'z');
  EXPECT_NE(ValidateAgentConfig(bad).message().find("zone_id of 300 characters"), std::string::npos);
  bad = c;
  bad.controller.occupancy = control::WeekSchedule{};  // not one occupied hour
  EXPECT_NE(ValidateAgentConfig(bad).message().find("occupancy"), std::string::npos);
  bad = c;
  bad.security_dir = "/nonexistent/plugtherm-security";  // --security: names the missing file
  EXPECT_NE(ValidateAgentConfig(bad).message().find("/nonexistent/plugtherm-security/ca.cert.pem"), std::string::npos)
      << ValidateAgentConfig(bad).message();
  bad = c;
  bad.dds_link = "wlan";  // --link
  EXPECT_NE(ValidateAgentConfig(bad).message().find("dds_link 'wlan'"), std::string::npos);
}

// The deadline follows the step the agent keeps: its period, its own timer when its indoor
// reading drives the steps, none in lockstep; one more step than the readings may go stale, and a
// retrain's wait for the trainer and its own training.
TEST(AgentConfig, TheSetpointDeadlineIsOneStepPastTheStaleLimitAndARetrain) {
  AgentConfig c;
  c.trainer = TrainerMode::kEmbedded;
  EXPECT_EQ(SetpointDeadlineMs(c), ((3 + 1) * 600 + 10) * 1000);
  c.home.step_every_s = 1;
  EXPECT_EQ(SetpointDeadlineMs(c), ((3 + 1) * 600 + 10) * 1000);  // no indoor reading: the ZoneStates' pace
  ReadingSourceConfig indoor;
  indoor.reading = control::Reading::kIndoorC;
  c.home.readings.push_back(indoor);
  EXPECT_EQ(SetpointDeadlineMs(c), (3 + 1 + 10) * 1000);
  c.trainer = TrainerMode::kRemote;
  c.remote_timeout_s = 10;
  EXPECT_EQ(SetpointDeadlineMs(c), (3 + 1 + 10 + 10) * 1000);
  c.stale_periods = 1000;  // the largest the keys take
  c.home.step_every_s = 86400;
  c.remote_timeout_s = 3600;
  EXPECT_EQ(SetpointDeadlineMs(c), dds::kMaxCommandDeadlineMs);  // a node takes it
  c.home.readings.clear();
  c.lockstep = true;
  EXPECT_EQ(SetpointDeadlineMs(c), 0);
}

}  // namespace
}  // namespace plugtherm::edge
