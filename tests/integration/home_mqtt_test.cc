// A real plugtherm-edge process in a "home": a real mosquitto broker on a free loopback port,
// a fake IIO sensor tree in a temporary folder, the test as Home Assistant and as a Zigbee
// outdoor sensor and radiator valve (over libmosquitto). Readings arrive, the set-point goes out,
// the discovery messages are what Home Assistant expects, bad payloads are refused and counted,
// presets, mode off and a manual target with its expiry work and are marked in the book, a
// vanished sensor file and a restarted broker make the agent hold, not stop.
#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/control/comfort_assumptions.h"
#include "core/dds/dds_node.h"
#include "core/storage/transitions_book.h"
#include "edge_agent/mqtt/mqtt_client.h"
#include "tests/integration/mosquitto_broker.h"
#include "zone_sim/distributed/child_process.h"

namespace plugtherm {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr char kZone[] = "living.room";  // a dot: topics keep it, discovery ids write it "__"
constexpr char kBase[] = "plugtherm/living.room";

// Home Assistant's side: every message seen, and the last one per topic.
class Observer {
 public:
  explicit Observer(const std::string& url) {
    edge::mqtt::ClientOptions o;
    o.broker = *edge::mqtt::ParseBrokerUrl(url);
    o.client_id = "test-observer";
    client_ = std::move(edge::mqtt::Client::Start(o)).value();
    (void)client_->Subscribe("#");  // not connected yet is fine: the client subscribes on connect
  }
  edge::mqtt::Client& client() { return *client_; }
  // Waits until `done` holds for the last message on `topic`.
  bool WaitFor(const std::string& topic, const std::function<bool(const std::string&)>& done, int seconds = 20) {
    const auto deadline = Clock::now() + std::chrono::seconds(seconds);
    while (Clock::now() < deadline) {
      Drain();
      auto it = last_.find(topic);
      if (it != last_.end() && done(it->second)) return true;
      client_->Wait(std::chrono::milliseconds(50));
    }
    return false;
  }
  // The state JSON once `done` holds for it.
  json WaitState(const std::function<bool(const json&)>& done, int seconds = 20) {
    json found;
    const bool ok = WaitFor(std::string(kBase) + "/state", [&](const std::string& p) {
      found = json::parse(p, nullptr, false);
      return !found.is_discarded() && done(found);
    }, seconds);
    return ok ? found : json();  // null: never held
  }
  void Publish(const std::string& topic, const std::string& payload, bool retain = false) {
    for (int i = 0; i < 100 && !client_->connected(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(client_->Publish(topic, payload, retain).ok());
  }
  int Count(const std::string& topic) {
    Drain();
    return counts_[topic];
  }
  std::string Last(const std::string& topic) {
    Drain();
    return last_[topic];
  }

 private:
  void Drain() {
    edge::mqtt::Event e;
    while (client_->Take(e))
      if (e.kind == edge::mqtt::Event::Kind::kMessage) {
        last_[e.topic] = e.payload;
        ++counts_[e.topic];
      }
  }
  std::unique_ptr<edge::mqtt::Client> client_;
  std::map<std::string, std::string> last_;
  std::map<std::string, int> counts_;
};

class HomeMqtt : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("plugtherm_home_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    iio_ = dir_ / "iio:device0";
    std::filesystem::create_directories(iio_);
    WriteSensor("in_temp_input", "21500\n");
    WriteSensor("in_humidityrelative_input", "45000\n");
    broker_ = std::make_unique<testing::MosquittoBroker>(dir_ / "broker");
    ASSERT_TRUE(broker_->Start());
    ha_ = std::make_unique<Observer>(broker_->url());
    ha_->Publish("test/outdoor", R"({"temperature": 5.5, "linkquality": 120})", true);
  }
  void TearDown() override {
    if (agent_) agent_->Stop();
    ha_.reset();
    broker_->Stop();
    std::filesystem::remove_all(dir_);
  }

  void WriteSensor(const std::string& file, const std::string& text) { std::ofstream(iio_ / file) << text; }

  void StartAgent(double manual_hold_hours, const std::string& extra_toml = "") {
    std::ofstream(dir_ / "edge.toml") << "zone_id = \"" << kZone << "\"\n"
        << "domain_id = " << kDomain << "\n"
        << "state_dir = \"" << (dir_ / "state").string() << "\"\n"
        << "trainer = \"embedded\"\n"
        << "occupied_from_hour = 0\noccupied_until_hour = 24\n"
        << "[mqtt]\nurl = \"" << broker_->url() << "\"\n"
        << "[readings]\nstep_every_s = 1\n"
        << "[readings.indoor_c]\nsource = \"iio\"\ndevice = \"" << iio_.string() << "\"\nmax_age_s = 5\n"
        << "[readings.indoor_rh_pct]\nsource = \"iio\"\ndevice = \"" << iio_.string() << "\"\n"
        << "[readings.outdoor_c]\nsource = \"mqtt\"\ntopic = \"test/outdoor\"\nfield = \"temperature\"\nmax_age_s = 4\n"
        << "[readings.solar_w_m2]\nsource = \"constant\"\nvalue = 0\n"
        << "[setpoint.mqtt]\ntopic = \"test/trv/set\"\npayload = '{\"current_heating_setpoint\": {setpoint}, \"system_mode\": \"{mode}\"}'\n"
        << "[home_assistant]\nname = \"Living room\"\nmanual_hold_hours = " << manual_hold_hours << "\n" << extra_toml;
    agent_ = std::make_unique<sim::distributed::ChildProcess>(
        "plugtherm-edge", std::vector<std::string>{PLUGTHERM_EDGE_BIN, "--config", (dir_ / "edge.toml").string()},
        (dir_ / "edge.log").string());
    ASSERT_TRUE(agent_->Start().ok());
  }
  // The outdoor sensor reports again (the agent's limit for it is 4 s).
  void OutdoorReports() { ha_->Publish("test/outdoor", R"({"temperature": 5.5})", true); }
  std::string Log() {
    std::ifstream in(dir_ / "edge.log");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  std::string Topic(const char* leaf) { return std::string(kBase) + leaf; }
  // Stops the agent and reads its book (empty, with a failure, when it cannot be read).
  std::vector<control::Transition> StopAndReadBook() {
    agent_->Stop();
    agent_.reset();
    auto book = storage::TransitionsBook::Open((dir_ / "state" / "book.sqlite").string());
    EXPECT_TRUE(book.ok()) << book.status().ToString();
    if (!book.ok()) return {};
    auto ts = (*book)->Load(kZone);
    EXPECT_TRUE(ts.ok());
    return ts.ok() ? std::move(ts).value() : std::vector<control::Transition>{};
  }

  // Whether the last line a dashboard printed for the zone ends in `state`.
  static bool LastLineEndsWith(const std::filesystem::path& out, const std::string& state) {
    std::ifstream in(out);
    std::string line, last;
    while (std::getline(in, line))
      if (line.rfind(std::string(kZone) + " ", 0) == 0) last = line;
    return last.size() >= state.size() && last.compare(last.size() - state.size(), state.size(), state) == 0;
  }

  static constexpr int kDomain = 184;
  std::filesystem::path dir_, iio_;
  std::unique_ptr<testing::MosquittoBroker> broker_;
  std::unique_ptr<Observer> ha_;
  std::unique_ptr<sim::distributed::ChildProcess> agent_;
};

// The discovery config of the climate entity, field by field (Home Assistant's MQTT climate
// schema), and of the PMV sensor.
TEST_F(HomeMqtt, AnnouncesItselfToHomeAssistant) {
  StartAgent(4);
  const std::string climate_topic = "homeassistant/climate/plugtherm_living__room/thermostat/config";
  ASSERT_TRUE(ha_->WaitFor(climate_topic, [](const std::string&) { return true; })) << Log();
  const json c = json::parse(ha_->Last(climate_topic));
  EXPECT_EQ(c["name"], "Thermostat");
  EXPECT_EQ(c["unique_id"], "plugtherm_living__room_thermostat");
  EXPECT_EQ(c["default_entity_id"], "climate.plugtherm_living_room_thermostat");  // Home Assistant's slug
  EXPECT_FALSE(c.contains("object_id"));  // retired by Home Assistant 2026.4
  EXPECT_EQ(c["device"]["identifiers"], json::array({"plugtherm_living__room"}));
  EXPECT_EQ(c["device"]["name"], "Living room");
  EXPECT_EQ(c["availability_topic"], Topic("/availability"));
  EXPECT_EQ(c["payload_available"], "online");
  EXPECT_EQ(c["payload_not_available"], "offline");
  EXPECT_EQ(c["mode_state_topic"], Topic("/mode"));
  EXPECT_EQ(c["mode_command_topic"], Topic("/mode/set"));
  EXPECT_EQ(c["modes"], json::array({"off", "auto"}));
  EXPECT_EQ(c["temperature_state_topic"], Topic("/target_c"));
  EXPECT_EQ(c["temperature_command_topic"], Topic("/target_c/set"));
  EXPECT_EQ(c["current_temperature_topic"], Topic("/current_c"));
  EXPECT_EQ(c["current_humidity_topic"], Topic("/current_rh"));
  EXPECT_EQ(c["preset_mode_state_topic"], Topic("/preset"));
  EXPECT_EQ(c["preset_mode_command_topic"], Topic("/preset/set"));
  EXPECT_EQ(c["preset_modes"], json::array({"comfort", "balanced", "eco"}));
  EXPECT_EQ(c["action_topic"], Topic("/action"));
  EXPECT_EQ(c["min_temp"], 20.0);
  EXPECT_EQ(c["max_temp"], 27.0);
  EXPECT_EQ(c["temp_step"], 0.5);
  EXPECT_EQ(c["temperature_unit"], "C");
  const std::string pmv_topic = "homeassistant/sensor/plugtherm_living__room/pmv/config";
  ASSERT_TRUE(ha_->WaitFor(pmv_topic, [](const std::string&) { return true; }));
  const json pmv = json::parse(ha_->Last(pmv_topic));
  EXPECT_EQ(pmv["state_topic"], Topic("/state"));
  EXPECT_EQ(pmv["value_template"], "{{ value_json.pmv }}");
  EXPECT_EQ(pmv["unique_id"], "plugtherm_living__room_pmv");
  EXPECT_EQ(pmv["default_entity_id"], "sensor.plugtherm_living_room_pmv");
  EXPECT_EQ(pmv["device"], c["device"]);
  EXPECT_TRUE(ha_->WaitFor(Topic("/availability"), [](const std::string& p) { return p == "online"; }));
  EXPECT_TRUE(ha_->WaitFor(Topic("/mode"), [](const std::string& p) { return p == "auto"; }));
  EXPECT_TRUE(ha_->WaitFor(Topic("/preset"), [](const std::string& p) { return p == "balanced"; }));
  for (const char* object : {"setpoint_source", "learnt_preference", "epsilon", "model_version", "last_retrain"})
    EXPECT_TRUE(ha_->WaitFor(std::string("homeassistant/sensor/plugtherm_living__room/") + object + "/config",
                             [this](const std::string& p) { return json::parse(p)["state_topic"] == Topic("/state"); })) << object;
  for (const char* object : {"trainer_reachable", "holding"})
    EXPECT_TRUE(ha_->WaitFor(std::string("homeassistant/binary_sensor/plugtherm_living__room/") + object + "/config",
                             [](const std::string& p) { return json::parse(p)["payload_on"] == "true"; })) << object;
}

TEST_F(HomeMqtt, ReadingsInSetpointOutCommandsChecked) {
  StartAgent(0.001);  // a manual target lasts 3.6 s
  // The IIO and MQTT readings reach the decision and the valve gets the set-point.
  json s = ha_->WaitState([](const json& j) { return j["indoor_c"] == 21.5 && j["holding"] == false; });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_EQ(s["indoor_rh_pct"], 45.0);
  EXPECT_TRUE(s["pmv"].is_number());
  ASSERT_TRUE(ha_->WaitFor("test/trv/set", [](const std::string&) { return true; }));
  const json valve = json::parse(ha_->Last("test/trv/set"));
  EXPECT_GE(valve["current_heating_setpoint"].get<double>(), 20.0);
  EXPECT_LE(valve["current_heating_setpoint"].get<double>(), 27.0);
  EXPECT_EQ(valve["system_mode"], "heat");
  EXPECT_TRUE(ha_->WaitFor(Topic("/current_c"), [](const std::string& p) { return p == "21.50"; }));
  // Heating while the room (21.5 C) is below the set-point, idle at or above it.
  EXPECT_TRUE(ha_->WaitFor(Topic("/action"), [](const std::string& p) { return p == "heating" || p == "idle"; })) << Log();

  // Garbage: refused, counted, the last good state kept.
  ha_->Publish("test/outdoor", "not json at all");
  ha_->Publish(Topic("/target_c/set"), "nan");
  ha_->Publish(Topic("/target_c/set"), "35");
  ha_->Publish(Topic("/preset/set"), "turbo");
  ha_->Publish(Topic("/mode/set"), "heat_cool");
  s = ha_->WaitState([](const json& j) { return j["rejected_commands"] == 4 && j["rejected_payloads"] == 1; });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_EQ(s["mode"], "auto");
  EXPECT_EQ(s["preset"], "balanced");
  EXPECT_NE(Log().find("refused a message on test/outdoor"), std::string::npos);

  // A preset changes the trade-off live; Home Assistant's own "none" brings back the configured one.
  OutdoorReports();
  ha_->Publish(Topic("/preset/set"), "eco");
  s = ha_->WaitState([](const json& j) { return j["preset"] == "eco"; });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_EQ(s["tradeoff"], 0.8);
  EXPECT_TRUE(ha_->WaitFor(Topic("/preset"), [](const std::string& p) { return p == "eco"; }));
  ha_->Publish(Topic("/preset/set"), "none");
  s = ha_->WaitState([](const json& j) { return j["tradeoff"] == 0.5; });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_EQ(s["preset"], "balanced");  // the configured trade-off is the balanced preset's
  EXPECT_EQ(s["rejected_commands"], 4);
  OutdoorReports();
  ha_->Publish(Topic("/preset/set"), "eco");
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["preset"] == "eco"; }).is_null());

  // A manual target goes out at once and wins until it expires; then learning resumes. Home
  // Assistant's turn-on resends "auto": that keeps the target.
  OutdoorReports();
  ha_->Publish(Topic("/target_c/set"), "24.5");
  ha_->Publish(Topic("/mode/set"), "auto");
  EXPECT_TRUE(ha_->WaitFor("test/trv/set", [](const std::string& p) { return json::parse(p)["current_heating_setpoint"] == 24.5; }, 5));
  s = ha_->WaitState([](const json& j) { return j["source"] == "manual"; }, 5);
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_EQ(s["setpoint_c"], 24.5);
  EXPECT_EQ(s["mode"], "auto");
  EXPECT_TRUE(s["manual_until_s"].is_number());
  OutdoorReports();
  s = ha_->WaitState([](const json& j) { return j["source"] != "manual" && j["holding"] == false; }, 10);
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_TRUE(s["manual_until_s"].is_null());
  EXPECT_NE(Log().find("manual target 24.5 C ended; learning resumes"), std::string::npos);
  EXPECT_TRUE(s["learnt_preference"].is_number());

  // Mode off: the valve is switched off at once and stays off at every step (Home Assistant's
  // Off means the device is off); the agent keeps recording.
  OutdoorReports();
  ha_->Publish(Topic("/mode/set"), "off");
  EXPECT_TRUE(ha_->WaitFor("test/trv/set", [](const std::string& p) { return json::parse(p)["system_mode"] == "off"; }, 5)) << Log();
  EXPECT_TRUE(ha_->WaitFor(Topic("/action"), [](const std::string& p) { return p == "off"; }, 5));
  s = ha_->WaitState([](const json& j) { return j["mode"] == "off"; });
  ASSERT_FALSE(s.is_null());
  const int64_t seq_off = s["book_seq"];
  const int sent = ha_->Count("test/trv/set");
  OutdoorReports();
  s = ha_->WaitState([&](const json& j) { return j["book_seq"].get<int64_t>() >= seq_off + 2; });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_GT(ha_->Count("test/trv/set"), sent);
  EXPECT_EQ(json::parse(ha_->Last("test/trv/set"))["system_mode"], "off");
  EXPECT_EQ(ha_->Last(Topic("/action")), "off");
  EXPECT_EQ(s["hvac_on"], false);

  // The manual steps are in the book, marked; the agent's own are not.
  const std::vector<control::Transition> ts = StopAndReadBook();
  int manual = 0, manual_245 = 0, own = 0;
  for (const auto& t : ts) {
    manual += t.manual;
    manual_245 += t.manual && t.setpoint_c == 24.5;
    own += !t.manual;
  }
  EXPECT_GE(manual_245, 1);
  EXPECT_GE(manual, manual_245 + 2);  // the mode-off steps
  EXPECT_GE(own, 1);
}

// The sensor file vanishes: hold, named in the state; it comes back: the agent goes on. The
// broker goes away: the agent holds (its MQTT reading goes stale), reconnects when the broker
// is back, announces itself again, and a kill -9 shows it unavailable through its last will.
TEST_F(HomeMqtt, HoldsThroughAVanishedSensorAndABrokerRestart) {
  StartAgent(4);
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["holding"] == false; }).is_null()) << Log();
  std::filesystem::remove(iio_ / "in_temp_input");
  json s = ha_->WaitState([](const json& j) { return j["holding"] == true; });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_NE(s["hold_reason"].get<std::string>().find("indoor_c: iio " + (iio_ / "in_temp_input").string()), std::string::npos)
      << s.dump();
  WriteSensor("in_temp_input", "99999999\n");  // 99999 C: impossible
  s = ha_->WaitState([](const json& j) { return j["hold_reason"].get<std::string>().find("implausible reading") != std::string::npos; });
  ASSERT_FALSE(s.is_null()) << Log();
  WriteSensor("in_temp_input", "22000\n");
  OutdoorReports();
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["holding"] == false && j["indoor_c"] == 22.0; }).is_null()) << Log();

  broker_->Stop();
  std::this_thread::sleep_for(std::chrono::seconds(6));  // longer than outdoor_c's 4 s limit
  ASSERT_TRUE(agent_->CheckAlive(false)) << Log();  // true: still running
  EXPECT_NE(Log().find("mqtt: disconnected"), std::string::npos);
  EXPECT_NE(Log().find("holding: outdoor_c: mqtt test/outdoor temperature: stale"), std::string::npos) << Log();

  ASSERT_TRUE(broker_->Start());
  ha_ = std::make_unique<Observer>(broker_->url());
  // No persistence: the broker lost every retained message; the agent announces itself again.
  EXPECT_TRUE(ha_->WaitFor(Topic("/availability"), [](const std::string& p) { return p == "online"; }, 40)) << Log();
  EXPECT_TRUE(ha_->WaitFor("homeassistant/climate/plugtherm_living__room/thermostat/config", [](const std::string&) { return true; }));
  OutdoorReports();
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["holding"] == false; }).is_null()) << Log();

  kill(agent_->pid(), SIGKILL);
  EXPECT_TRUE(ha_->WaitFor(Topic("/availability"), [](const std::string& p) { return p == "offline"; }, 90));
}

// A device on DDS that asks for the agent's Setpoint deadline (steps every 1 s, readings stale
// after 3, a retrain allowed 10 s: a Setpoint at least every 14 s, edge::SetpointDeadlineMs) is
// told when the agent stops deciding though its process lives: its indoor sensor's file becomes
// a FIFO nobody writes, so the agent's read hangs (as a wedged sysfs or network file would) while
// Fast DDS's threads keep its liveliness. `plugtherm-dash watch --deadline 14` shows it late;
// once the read returns, on time and alive again. A dashboard asking more often than the agent
// promises is not paired with it and says so (unheard).
TEST_F(HomeMqtt, ADeviceOnDdsSeesItsAgentStuck) {
  dds::NodeOptions o;
  o.domain_id = kDomain;
  o.name = "test-device";
  o.command_deadline_ms = 14000;
  auto device = dds::Node::Create(o);
  ASSERT_TRUE(device.ok()) << device.status().ToString();
  auto setpoints = (*device)->MakeWatchReader<msg::Setpoint>();
  ASSERT_TRUE(setpoints.ok());
  bool heard = false;
  std::string writer;
  auto until = [&](const std::function<bool()>& done, int seconds) {
    const auto end = Clock::now() + std::chrono::seconds(seconds);
    msg::Setpoint sp;
    std::string w;
    while (Clock::now() < end) {
      while (setpoints->Take(sp, w))
        if (sp.zone_id() == kZone) heard = true, writer = w;
      if (done()) return true;
      setpoints->Wait(std::chrono::milliseconds(50));
    }
    return false;
  };
  const std::filesystem::path watch_out = dir_ / "watch.txt";
  auto dash_says = [&](const std::string& state) { return LastLineEndsWith(watch_out, state); };
  StartAgent(4);
  sim::distributed::ChildProcess dash("plugtherm-dash", {PLUGTHERM_DASH_BIN, "--domain", std::to_string(kDomain), "watch",
                                                         "--deadline", "14"}, watch_out.string());
  ASSERT_TRUE(dash.Start().ok());
  // One that asks for a Setpoint every 5 s, more often than the agent promises: DDS pairs them not.
  const std::filesystem::path eager_out = dir_ / "watch_eager.txt";
  sim::distributed::ChildProcess eager("plugtherm-dash", {PLUGTHERM_DASH_BIN, "--domain", std::to_string(kDomain), "watch",
                                                          "--deadline", "5"}, eager_out.string());
  ASSERT_TRUE(eager.Start().ok());
  ASSERT_TRUE(until([&] { return heard && dash_says(" alive"); }, 30)) << Log();
  EXPECT_FALSE(setpoints->Late(kZone));
  EXPECT_TRUE(until([&] { return LastLineEndsWith(eager_out, " unheard"); }, 10));
  eager.Stop();

  const std::filesystem::path sensor = iio_ / "in_temp_input";
  std::filesystem::remove(sensor);
  ASSERT_EQ(mkfifo(sensor.c_str(), 0600), 0);
  const auto stuck = Clock::now();
  EXPECT_TRUE(until([&] { return setpoints->Late(kZone); }, 40));
  RecordProperty("late_after_ms", static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - stuck).count()));
  EXPECT_TRUE(setpoints->WriterAlive(writer));  // alive, only not deciding
  EXPECT_TRUE(until([&] { return dash_says(" late"); }, 10));

  // Free the read: a plain file in the FIFO's place for the reads after, then the value.
  const int fifo = open(sensor.c_str(), O_WRONLY);  // the agent waits on the read end
  ASSERT_GE(fifo, 0);
  WriteSensor("in_temp_input.new", "21500\n");
  std::filesystem::rename(iio_ / "in_temp_input.new", sensor);
  ASSERT_EQ(write(fifo, "21500\n", 6), 6);
  close(fifo);
  EXPECT_TRUE(until([&] { return !setpoints->Late(kZone); }, 15)) << Log();
  EXPECT_TRUE(until([&] { return dash_says(" alive"); }, 10));
}

// A sensor that dies does not leave the heat pump on a stale set-point for ever: after
// stale_fallback_minutes the valve goes to the safe state (heating: the frost set-point; the
// cooling months: off), the state and AgentStatus say so, and the readings coming back end it.
TEST_F(HomeMqtt, ADeadSensorEndsInASafeState) {
  StartAgent(4, "[safety]\nstale_fallback_minutes = 0.05\nfrost_protection_c = 7\n");  // 3 s
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["holding"] == false; }).is_null()) << Log();
  std::filesystem::remove(iio_ / "in_temp_input");
  json s = ha_->WaitState([](const json& j) { return j["safe_state"].is_string(); });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_NE(s["safe_state"].get<std::string>().find("readings missing for"), std::string::npos) << s.dump();
  EXPECT_NE(s["hold_reason"].get<std::string>().find("safe state"), std::string::npos) << s.dump();
  const time_t now = time(nullptr);
  struct tm local {};
  localtime_r(&now, &local);
  const bool cooling = control::ComfortAssumptions{}.IsSummer(local.tm_mon + 1);
  EXPECT_TRUE(ha_->WaitFor("test/trv/set", [cooling](const std::string& p) {
    const json v = json::parse(p);
    return cooling ? v["system_mode"] == "off" : v["current_heating_setpoint"] == 7.0 && v["system_mode"] == "heat";
  }, 10)) << ha_->Last("test/trv/set");
  WriteSensor("in_temp_input", "21500\n");
  OutdoorReports();
  s = ha_->WaitState([](const json& j) { return j["holding"] == false && j["safe_state"].is_null(); });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_NE(Log().find("safe state"), std::string::npos);
}

// A radiator valve that reports its running state (zigbee2mqtt) and no energy: Home Assistant's
// action follows the valve, and the book's energy is time running x the rated power.
TEST_F(HomeMqtt, TheDeviceSaysWhatItDoesAndWhatItUses) {
  StartAgent(4, "[device]\nrunning_topic = \"test/trv\"\nrunning_field = \"running_state\"\nrated_power_w = 3600\n");
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["holding"] == false; }).is_null()) << Log();
  ha_->Publish("test/trv", R"({"running_state": "heat", "local_temperature": 21.5})", true);
  EXPECT_TRUE(ha_->WaitFor(Topic("/action"), [](const std::string& p) { return p == "heating"; })) << Log();
  // Steps with the outdoor sensor kept fresh (its limit is 4 s): the book_seq `more` steps on.
  auto steps_on = [this](int64_t more) {
    const int64_t from = ha_->WaitState([](const json&) { return true; })["book_seq"].get<int64_t>();
    for (int i = 0; i < 20; ++i) {
      OutdoorReports();
      if (!ha_->WaitState([&](const json& j) { return j["book_seq"].get<int64_t>() >= from + more; }, 1).is_null()) return from;
    }
    ADD_FAILURE() << "the agent did not step:\n" << Log();
    return from;
  };
  steps_on(4);
  ha_->Publish("test/trv", R"({"running_state": "idle"})", true);
  EXPECT_TRUE(ha_->WaitFor(Topic("/action"), [](const std::string& p) { return p == "idle"; })) << Log();
  steps_on(1);  // the step that held both states
  const int64_t idle_from = steps_on(3);
  ha_->Publish("test/trv", "garbage", true);
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["rejected_payloads"] == 1; }).is_null()) << Log();
  double running_kwh = 0, idle_kwh = 0;
  for (const auto& t : StopAndReadBook()) (t.seq > idle_from ? idle_kwh : running_kwh) += t.energy_kwh;
  EXPECT_GT(running_kwh, 0.001) << "3.6 kW for a few 1 s steps";  // 1 Wh a second
  EXPECT_EQ(idle_kwh, 0.0);
}

// A heat pump switched between heating and cooling, with [device] changeover = "auto": it starts
// heating a cold day's room, and when the sun takes the room past comfort with the heat idle,
// the thermostat turns it to cooling from what it measures, in a month the calendar calls winter
// or summer alike.
TEST_F(HomeMqtt, AnAutoChangeoverCoolsARoomTheSunWarmed) {
  StartAgent(4, "[device]\nrunning_topic = \"test/trv\"\nrunning_field = \"running_state\"\nchangeover = \"auto\"\n"
                "changeover_evidence_s = 3\n");
  ha_->Publish("test/trv", R"({"running_state": "idle"})", true);
  EXPECT_TRUE(ha_->WaitFor("test/trv/set", [](const std::string& p) { return json::parse(p)["system_mode"] == "heat"; }))
      << ha_->Last("test/trv/set") << Log();
  WriteSensor("in_temp_input", "30500\n");
  for (int i = 0; i < 30 && ha_->Last("test/trv/set").find("\"cool\"") == std::string::npos; ++i) {
    OutdoorReports();
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  EXPECT_NE(ha_->Last("test/trv/set").find("\"system_mode\": \"cool\""), std::string::npos) << ha_->Last("test/trv/set") << Log();
  EXPECT_NE(Log().find("changeover: cooling from now on"), std::string::npos) << Log();
}

// The changeover's evidence survives a kill -9: the restarted agent's first step goes on from
// the warm room's evidence against heating, where one started afresh would count from nothing.
TEST_F(HomeMqtt, AChangeoverResumesItsEvidenceAfterARestart) {
  const std::string device = "[device]\nrunning_topic = \"test/trv\"\nrunning_field = \"running_state\"\nchangeover = \"auto\"\n"
                             "changeover_evidence_s = 100000\n";  // never turns here
  const auto saved = [this]() {
    std::ifstream in(dir_ / "state" / "changeover.json");
    return json::parse(std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}, nullptr, false);
  };
  StartAgent(4, device);
  ha_->Publish("test/trv", R"({"running_state": "idle"})", true);
  WriteSensor("in_temp_input", "30500\n");
  for (int i = 0; i < 30 && !(saved().is_object() && saved()["far_s"].get<double>() >= 4); ++i) {
    OutdoorReports();
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  ASSERT_TRUE(saved().is_object() && saved()["far_s"].get<double>() >= 4) << saved().dump() << Log();
  kill(agent_->pid(), SIGKILL);
  agent_->CheckAlive(false);
  const json at_kill = saved();
  ASSERT_EQ(at_kill["side"], "heat") << at_kill.dump();
  OutdoorReports();
  StartAgent(4, device);
  json first;
  for (int i = 0; i < 300 && first.is_null(); ++i) {
    if (i % 10 == 0) OutdoorReports();
    const json now = saved();
    if (now.is_object() && now["last_time"] != at_kill["last_time"]) first = now;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_FALSE(first.is_null()) << "the restarted agent never stepped:\n" << Log();
  // 12 h of memory: the seconds between decay it by far less than 1 %.
  EXPECT_GE(first["far_s"].get<double>(), 0.99 * at_kill["far_s"].get<double>()) << at_kill.dump() << " then " << first.dump();
  EXPECT_NE(Log().find("changeover: resumed on the heating side"), std::string::npos) << Log();
}

// A Home Assistant person over mqtt_statestream: "not_home" switches the device off in hours the
// schedule calls occupied (all of them here), "home" brings it back, nonsense is refused.
TEST_F(HomeMqtt, APresenceSensorWinsOverTheSchedule) {
  StartAgent(4, "[presence]\ntopic = \"homeassistant/person/alice/state\"\n");
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["hvac_on"] == true; }).is_null()) << Log();
  ha_->Publish("homeassistant/person/alice/state", "not_home", true);
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["hvac_on"] == false && j["source"] == "unoccupied"; }).is_null())
      << Log();
  EXPECT_TRUE(ha_->WaitFor("test/trv/set", [](const std::string& p) { return p.find("\"off\"") != std::string::npos; }))
      << ha_->Last("test/trv/set");
  ha_->Publish("homeassistant/person/alice/state", "in the garden", true);
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["rejected_payloads"] == 1; }).is_null()) << Log();
  EXPECT_EQ(json::parse(ha_->Last(Topic("/state")))["source"], "unoccupied") << "a refused state changed what it knew";
  ha_->Publish("homeassistant/person/alice/state", "home", true);
  OutdoorReports();
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["hvac_on"] == true; }).is_null()) << Log();
}

// A Nord Pool price sensor through mqtt_statestream: the state says the price now and the hours
// ahead, and the heat pump's energy (from its running time here) is billed at it; a price in
// EUR/MWh by mistake is refused and changes nothing.
TEST_F(HomeMqtt, ThePriceSensorBillsTheEnergy) {
  StartAgent(4,
             "[device]\nrunning_topic = \"test/trv\"\nrunning_field = \"running_state\"\nrated_power_w = 3600\n"
             "[price]\ntopic = \"homeassistant/sensor/nordpool/state\"\nfield = \"state\"\ntoday_field = \"today\"\n"
             "tomorrow_field = \"tomorrow\"\n");
  std::string today = "[";
  for (int h = 0; h < 24; ++h) today += (h ? ", " : "") + std::to_string(0.2 + 0.01 * h);
  today += "]";
  ha_->Publish("homeassistant/sensor/nordpool/state", R"({"state": 0.31, "today": )" + today + R"(, "tomorrow": null})", true);
  ha_->Publish("test/trv", R"({"running_state": "heat"})", true);
  json state;
  for (int i = 0; i < 20 && state.is_null(); ++i) {
    OutdoorReports();
    state = ha_->WaitState([](const json& j) { return j["price_eur_kwh"] == 0.31 && j["cost_eur"].get<double>() > 0; }, 1);
  }
  ASSERT_FALSE(state.is_null()) << Log();
  EXPECT_FALSE(state["prices_ahead_eur_kwh"].empty()) << state.dump();
  EXPECT_LE(state["prices_ahead_eur_kwh"].size(), 24u);
  ha_->Publish("homeassistant/sensor/nordpool/state", R"({"state": 310.0})", true);
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["rejected_payloads"] == 1; }).is_null()) << Log();
  EXPECT_EQ(json::parse(ha_->Last(Topic("/state")))["price_eur_kwh"], 0.31);
  EXPECT_NE(Log().find("is not a price in -10..10 EUR/kWh"), std::string::npos) << Log();
}

// A person's mode and preset survive a kill -9: the restarted agent keeps a device that was
// switched off, off.
TEST_F(HomeMqtt, ARestartKeepsWhatThePersonSet) {
  StartAgent(4);
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["holding"] == false; }).is_null()) << Log();
  ha_->Publish(Topic("/preset/set"), "comfort");
  ha_->Publish(Topic("/mode/set"), "off");
  ASSERT_FALSE(ha_->WaitState([](const json& j) { return j["mode"] == "off" && j["preset"] == "comfort"; }).is_null()) << Log();
  kill(agent_->pid(), SIGKILL);
  agent_->CheckAlive(false);
  ASSERT_TRUE(ha_->WaitFor(Topic("/availability"), [](const std::string& p) { return p == "offline"; }, 30));
  const int sent = ha_->Count("test/trv/set");
  ha_->Publish(Topic("/state"), "", true);  // clears the retained state: what comes next is the new agent's
  OutdoorReports();
  StartAgent(4);
  ASSERT_TRUE(ha_->WaitFor(Topic("/availability"), [](const std::string& p) { return p == "online"; }));
  json s = ha_->WaitState([](const json& j) { return j["book_seq"].get<int64_t>() > 0 && j["holding"] == false; });
  ASSERT_FALSE(s.is_null()) << Log();
  EXPECT_EQ(s["mode"], "off");
  EXPECT_EQ(s["preset"], "comfort");
  EXPECT_EQ(s["tradeoff"], 0.2);
  // The restarted agent switches the device off again, never on.
  EXPECT_GT(ha_->Count("test/trv/set"), sent);
  EXPECT_EQ(json::parse(ha_->Last("test/trv/set"))["system_mode"], "off");
  EXPECT_NE(Log().find("home settings restored: mode off, preset comfort"), std::string::npos) << Log();
}

}  // namespace
}  // namespace plugtherm
