// The edge's MQTT client against a real mosquitto TLS listener, with a CA, a server and a client
// certificate made here by the openssl command: it connects and carries messages when the
// broker's certificate chains to its CA, refuses a broker whose certificate another CA signed
// (saying why), and gets in where the broker requires a client certificate only with one; the
// agent connects from its TOML keys. DDS domain 188.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "edge_agent/mqtt/mqtt_client.h"
#include "tests/integration/mosquitto_broker.h"
#include "zone_sim/distributed/child_process.h"

namespace plugtherm {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// openssl, quietly; false when it failed.
bool Openssl(const std::string& args) { return std::system(("openssl " + args + " >/dev/null 2>&1").c_str()) == 0; }

// A CA in `dir`/<name>.crt and .key, and a certificate for `cn` signed by it (IP and DNS names
// for the loopback, which the client checks against the host it connects to).
bool MakeCa(const fs::path& dir, const std::string& name) {
  return Openssl("req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 -subj /CN=" + name +
                 " -keyout " + (dir / (name + ".key")).string() + " -out " + (dir / (name + ".crt")).string());
}
bool MakeCert(const fs::path& dir, const std::string& ca, const std::string& name) {
  const std::string key = (dir / (name + ".key")).string(), csr = (dir / (name + ".csr")).string();
  std::ofstream(dir / "san.ext") << "subjectAltName=IP:127.0.0.1,DNS:localhost\n";
  return Openssl("req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -subj /CN=" + name + " -keyout " + key +
                 " -out " + csr) &&
         Openssl("x509 -req -days 2 -in " + csr + " -CA " + (dir / (ca + ".crt")).string() + " -CAkey " +
                 (dir / (ca + ".key")).string() + " -CAcreateserial -extfile " + (dir / "san.ext").string() + " -out " +
                 (dir / (name + ".crt")).string());
}

class MqttTls : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("plugtherm_tls_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_TRUE(MakeCa(dir_, "ca") && MakeCa(dir_, "rogue_ca")) << "openssl could not make the test CAs";
    ASSERT_TRUE(MakeCert(dir_, "ca", "broker") && MakeCert(dir_, "rogue_ca", "rogue_broker") && MakeCert(dir_, "ca", "client"));
    // mosquitto started as root reads its key as the mosquitto user: these test keys may be public.
    for (const char* key : {"broker.key", "rogue_broker.key"})
      fs::permissions(dir_ / key, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  }
  void TearDown() override {
    if (broker_) broker_->Stop();
    fs::remove_all(dir_);
  }
  void StartBroker(const std::string& cert, bool require_client_cert) {
    broker_ = std::make_unique<testing::MosquittoBroker>(
        dir_ / ("broker_" + cert), "cafile " + Path("ca.crt") + "\ncertfile " + Path(cert + ".crt") + "\nkeyfile " +
                                       Path(cert + ".key") + "\nrequire_certificate " + (require_client_cert ? "true" : "false") + "\n");
    ASSERT_TRUE(broker_->Start());
  }
  std::unique_ptr<edge::mqtt::Client> Connect(edge::mqtt::TlsFiles tls) {
    edge::mqtt::ClientOptions o;
    o.broker = *edge::mqtt::ParseBrokerUrl(broker_->url());
    o.client_id = "tls-test";
    o.tls = std::move(tls);
    auto client = edge::mqtt::Client::Start(o);
    EXPECT_TRUE(client.ok()) << client.status().ToString();
    return client.ok() ? std::move(client).value() : nullptr;
  }
  // Waits for the first connect; the error lines libmosquitto reported meanwhile go to `errors`.
  static bool Connected(edge::mqtt::Client& c, std::string* errors, int seconds = 5) {
    const auto deadline = Clock::now() + std::chrono::seconds(seconds);
    for (edge::mqtt::Event e; Clock::now() < deadline;) {
      while (c.Take(e)) {
        if (e.kind == edge::mqtt::Event::Kind::kConnected && e.code == 0) return true;
        if (e.kind == edge::mqtt::Event::Kind::kError && errors) *errors += e.payload + "\n";
      }
      c.Wait(std::chrono::milliseconds(50));
    }
    return false;
  }
  std::string Path(const std::string& file) const { return (dir_ / file).string(); }

  fs::path dir_;
  std::unique_ptr<testing::MosquittoBroker> broker_;
};

TEST_F(MqttTls, ConnectsToABrokerItsCaSignedAndCarriesMessages) {
  StartBroker("broker", false);
  EXPECT_EQ(broker_->url().substr(0, 8), "mqtts://");
  auto c = Connect({Path("ca.crt"), "", ""});
  ASSERT_TRUE(c && Connected(*c, nullptr)) << "no TLS connection to a broker the CA signed";
  ASSERT_TRUE(c->Subscribe("tls/echo").ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(c->Publish("tls/echo", "over tls", false).ok());
  bool echoed = false;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  for (edge::mqtt::Event e; !echoed && Clock::now() < deadline; c->Wait(std::chrono::milliseconds(50)))
    while (c->Take(e)) echoed |= e.kind == edge::mqtt::Event::Kind::kMessage && e.payload == "over tls";
  EXPECT_TRUE(echoed);
}

TEST_F(MqttTls, RefusesABrokerAnotherCaSigned) {
  StartBroker("rogue_broker", false);
  auto c = Connect({Path("ca.crt"), "", ""});
  ASSERT_TRUE(c);
  std::string errors;
  EXPECT_FALSE(Connected(*c, &errors, 4)) << "connected to a broker whose certificate the CA did not sign";
  EXPECT_NE(errors.find("certificate verify failed"), std::string::npos) << errors;
}

TEST_F(MqttTls, AClientCertificateWhereTheBrokerRequiresOne) {
  StartBroker("broker", true);
  auto without = Connect({Path("ca.crt"), "", ""});
  ASSERT_TRUE(without);
  EXPECT_FALSE(Connected(*without, nullptr, 3)) << "a broker requiring client certificates let one in without";
  auto with = Connect({Path("ca.crt"), Path("client.crt"), Path("client.key")});
  ASSERT_TRUE(with);
  EXPECT_TRUE(Connected(*with, nullptr));
}

// plugtherm-edge itself, from its TOML: [mqtt] url = "mqtts://..." and ca_file reach the broker,
// which sees the agent announce itself.
TEST_F(MqttTls, TheAgentConnectsWithItsTomlKeys) {
  StartBroker("broker", false);
  auto observer = Connect({Path("ca.crt"), "", ""});
  ASSERT_TRUE(observer && Connected(*observer, nullptr));
  ASSERT_TRUE(observer->Subscribe("plugtherm/tls-zone/availability").ok());
  std::ofstream(dir_ / "edge.toml") << "zone_id = \"tls-zone\"\ndomain_id = 188\nstate_dir = \"" << Path("state")
                                    << "\"\ntrainer = \"embedded\"\n[mqtt]\nurl = \"" << broker_->url() << "\"\nca_file = \""
                                    << Path("ca.crt") << "\"\n";
  sim::distributed::ChildProcess agent("plugtherm-edge", {PLUGTHERM_EDGE_BIN, "--config", Path("edge.toml")}, Path("edge.log"));
  ASSERT_TRUE(agent.Start().ok());
  bool online = false;
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  for (edge::mqtt::Event e; !online && Clock::now() < deadline; observer->Wait(std::chrono::milliseconds(50)))
    while (observer->Take(e)) online |= e.kind == edge::mqtt::Event::Kind::kMessage && e.payload == "online";
  agent.Stop();
  std::ifstream log(Path("edge.log"));
  EXPECT_TRUE(online) << std::string(std::istreambuf_iterator<char>(log), {});
}

}  // namespace
}  // namespace plugtherm
