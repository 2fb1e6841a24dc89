// plugtherm-sim run --mqtt: the simulator as the house over a real mosquitto broker, each zone's
// plugtherm-edge reading its readings and writing its set-point on MQTT only (the trainer on DDS),
// in lockstep: the KPIs equal the in-process run's bit for bit, and the agents' books hold every
// step. DDS domain 185.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/storage/transitions_book.h"
#include "tests/integration/mosquitto_broker.h"

namespace plugtherm {
namespace {

nlohmann::json ReadJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, false);
}

// The same run in-process and with the simulator as the house over MQTT: equal KPIs.
void ExpectMqttHouseEqualsInProcess(const std::string& building, const std::string& season, const std::string& tradeoff) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_mqtt_house_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  testing::MosquittoBroker broker(dir / "broker");
  ASSERT_TRUE(broker.Start());
  const std::string data = PLUGTHERM_SIM_DATA;
  const std::string args = std::string(PLUGTHERM_SIM_BIN) + " run --building " + data + "/buildings/" + building + ".toml --weather " +
                           data + "/weather/GRC_Athens.167160_IWEC.epw --season " + season + " --controller nfq --tradeoff " + tradeoff +
                           " --seed 3 --zones 2 --days 3";
  ASSERT_EQ(std::system((args + " --json " + (dir / "inproc.json").string()).c_str()), 0);
  ASSERT_EQ(std::system((args + " --json " + (dir / "mqtt.json").string() + " --mqtt " + broker.url() +
                         " --domain 185 --state-dir " + (dir / "state").string()).c_str()),
            0);
  const nlohmann::json a = ReadJson(dir / "inproc.json"), b = ReadJson(dir / "mqtt.json");
  for (const char* key : {"energy_kwh", "mean_abs_pmv", "frac_abs_pmv_gt_0_5", "discomfort_kh", "retrains", "terminal_events", "msatd"})
    EXPECT_EQ(a[key], b[key]) << key;
  for (int zone = 0; zone < 2; ++zone) EXPECT_EQ(a["per_zone"][zone]["energy_kwh"], b["per_zone"][zone]["energy_kwh"]) << zone;
  EXPECT_EQ(b["setpoint_misses"], 0);
  EXPECT_GE(b["retrains"].get<int>(), 2);
  // The agents were configured for the MQTT house, and heard it: their books hold the season.
  for (const char* zone : {"zone0", "zone1"}) {
    std::ifstream cfg(dir / "state" / (std::string(zone) + ".toml"));
    const std::string text{std::istreambuf_iterator<char>(cfg), std::istreambuf_iterator<char>()};
    EXPECT_NE(text.find("zone_state_topic = \"plugtherm-sim/" + std::string(zone) + "/state\""), std::string::npos) << text;
    auto book = storage::TransitionsBook::Open((dir / "state" / zone / "book.sqlite").string());
    ASSERT_TRUE(book.ok()) << book.status().ToString();
    EXPECT_GT(*(*book)->Count(zone), 100);
  }
  broker.Stop();
  std::filesystem::remove_all(dir);
}

TEST(MqttHouse, KpisEqualTheInProcessRun) { ExpectMqttHouseEqualsInProcess("athens_office", "summer", "0.5"); }

// BESTEST 900's ideal system heats and cools: on sunny winter noons it cools, the house's JSON
// says so (hvac_running), and the agents' rule follows it as the in-process controller's does.
TEST(MqttHouse, AHeatPumpThatAlsoCoolsIsHeardBothWays) { ExpectMqttHouseEqualsInProcess("bestest900", "winter", "1"); }

// --no-energy-meter: the house sends its heat pump's running state (stamped, as zigbee2mqtt's
// radiator valves do) and no energy. The agent's energy, time running x the plate's rated power,
// runs whenever and only when the metered run's does, and differs from it only by the heat pump's
// COP against its rating point (a factor within 0.6-1.6 in Athens' winter). The rule ignores the
// energy, so the house lives the same three days either way.
TEST(MqttHouse, WithoutAMeterTheAgentTimesItsHeatPump) {
  const auto dir = std::filesystem::temp_directory_path() / ("plugtherm_mqtt_nometer_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  testing::MosquittoBroker broker(dir / "broker");
  ASSERT_TRUE(broker.Start());
  const std::string data = PLUGTHERM_SIM_DATA;
  const std::string args = std::string(PLUGTHERM_SIM_BIN) + " run --building " + data + "/buildings/athens_office.toml --weather " +
                           data + "/weather/GRC_Athens.167160_IWEC.epw --season winter --controller pmv-rule --tradeoff 0.5" +
                           " --seed 2 --days 3 --mqtt " + broker.url() + " --domain 185";
  for (const char* run : {"metered", "unmetered"}) {
    const std::string flags = std::string(run) == "unmetered" ? " --no-energy-meter" : "";
    ASSERT_EQ(std::system((args + flags + " --json " + (dir / run).string() + ".json --state-dir " + (dir / run).string()).c_str()), 0) << run;
  }
  const nlohmann::json a = ReadJson(dir / "metered.json"), b = ReadJson(dir / "unmetered.json");
  for (const char* key : {"energy_kwh", "mean_abs_pmv"}) EXPECT_EQ(a[key], b[key]) << key;
  std::ifstream cfg(dir / "unmetered" / "zone0.toml");
  const std::string text{std::istreambuf_iterator<char>(cfg), std::istreambuf_iterator<char>()};
  EXPECT_NE(text.find("running_topic = \"plugtherm-sim/zone0/device\""), std::string::npos) << text;
  std::vector<control::Transition> books[2];
  for (int i = 0; i < 2; ++i) {
    auto book = storage::TransitionsBook::Open((dir / (i == 0 ? "metered" : "unmetered") / "zone0" / "book.sqlite").string());
    ASSERT_TRUE(book.ok()) << book.status().ToString();
    auto loaded = (*book)->Load("zone0");
    ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
    books[i] = *loaded;
  }
  ASSERT_EQ(books[0].size(), books[1].size());
  ASSERT_GT(books[0].size(), 100u);
  int running = 0;
  for (size_t k = 0; k < books[0].size(); ++k) {
    const double metered = books[0][k].energy_kwh, estimated = books[1][k].energy_kwh;
    if (metered < 1e-6) {
      EXPECT_LT(estimated, 1e-5) << "step " << k << ": the estimate ran while the heat pump did not";
      continue;
    }
    ++running;
    EXPECT_GT(estimated, 0.6 * metered) << "step " << k;
    EXPECT_LT(estimated, 1.6 * metered) << "step " << k;
  }
  EXPECT_GT(running, 20) << "the heat pump hardly ran: the comparison says nothing";
  broker.Stop();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plugtherm
