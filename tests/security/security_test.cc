// DDS-Security with the files of deploy/security/make-pki.sh, on real Fast DDS participants in
// this process (domains 202..205): who may join, read and write is what the governance and the
// per-identity permissions say. PLUGTHERM_TEST_SECURITY_OFF=1 runs the same tests with security
// off, which must fail them (that is how the tests were checked).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include "core/dds/dds_node.h"
#include "core/dds/security.h"
#include "core/dds/topics.h"

namespace plugtherm {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("plugtherm_pki_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    const std::string other = dir_.string() + "-other";
    fs::remove_all(other);
    const std::string make = std::string(PLUGTHERM_MAKE_PKI) + " " + dir_.string() + " zA zB >/dev/null";
    const std::string bad = std::string(PLUGTHERM_BAD_IDENTITIES) + " " + dir_.string() + " " + other + " >/dev/null";
    ASSERT_EQ(std::system(make.c_str()), 0);
    ASSERT_EQ(std::system(bad.c_str()), 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    fs::remove_all(dir_.string() + "-other");
  }

  static dds::NodeOptions Secure(int domain, const std::string& identity, std::vector<std::string> partitions = {},
                                 const std::string& dir = "") {
    dds::NodeOptions o{domain, "security-test/" + identity, ""};
    const char* off = std::getenv("PLUGTHERM_TEST_SECURITY_OFF");
    if (off != nullptr && std::string(off) == "1") return o;
    o.security_dir = dir.empty() ? dir_.string() : dir;
    o.identity = identity;
    // An edge agent reads in the partitions it writes in, as plugtherm-edge does.
    if (identity.rfind("edge-", 0) == 0) o.read_partitions = partitions;
    o.write_partitions = std::move(partitions);
    return o;
  }
  static void Run(const std::string& command) { ASSERT_EQ(std::system((command + " >/dev/null").c_str()), 0) << command; }
  static std::string MakePki() { return std::string(PLUGTHERM_MAKE_PKI); }
  static std::unique_ptr<dds::Node> Open(const dds::NodeOptions& o) {
    auto node = dds::Node::Create(o);
    EXPECT_TRUE(node.ok()) << node.status().ToString();
    return node.ok() ? std::move(node).value() : nullptr;
  }
  template <typename T>
  static bool Hears(dds::Reader<T>& r, milliseconds within, T& out) {
    const auto deadline = std::chrono::steady_clock::now() + within;
    while (std::chrono::steady_clock::now() < deadline) {
      if (r.Take(out)) return true;
      r.Wait(milliseconds(100));
    }
    return false;
  }
  static inline fs::path dir_;
};

msg::ModelUpdate Model(const std::string& zone) {
  msg::ModelUpdate m;
  m.zone_id(zone);
  m.version(7);
  return m;
}

msg::ZoneState State(const std::string& zone) {
  msg::ZoneState s;
  s.zone_id(zone);
  s.step(1);
  s.indoor_c(20.5);
  return s;
}

// A participant without a certificate sees nothing of the house and is heard by no one, while
// a certified agent on the same domain hears the trainer.
TEST_F(Security, ParticipantWithoutCertificateIsShutOut) {
  constexpr int kDomain = 202;
  auto trainer = Open(Secure(kDomain, dds::kTrainerIdentity));
  auto agent = Open(Secure(kDomain, dds::EdgeIdentity("zA"), {"zA"}));
  auto outsider = Open({kDomain, "security-test/outsider", ""});
  ASSERT_TRUE(trainer && agent && outsider);
  auto models = *trainer->MakeWriter<msg::ModelUpdate>();
  auto agent_models = *agent->MakeReader<msg::ModelUpdate>();
  auto agent_states = *agent->MakeReader<msg::ZoneState>();
  auto spy = *outsider->MakeReader<msg::ModelUpdate>();
  auto forged = *outsider->MakeWriter<msg::ZoneState>();
  ASSERT_TRUE(models.Write(Model("zA")).ok());
  msg::ModelUpdate heard;
  ASSERT_TRUE(Hears(agent_models, seconds(20), heard)) << "the certified agent must hear the trainer";
  EXPECT_EQ(heard.version(), 7u);
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(forged.Write(State("zA")).ok());
    std::this_thread::sleep_for(milliseconds(100));
  }
  msg::ZoneState state;
  EXPECT_FALSE(Hears(agent_states, seconds(1), state)) << "a sample from a participant without certificate was accepted";
  EXPECT_FALSE(Hears(spy, seconds(1), heard)) << "a participant without certificate read the trainer's model";
  EXPECT_EQ(spy.MatchedWriters(), 0);
  EXPECT_EQ(forged.MatchedReaders(), 0);
}

// The dashboard reads; it cannot write a model (its permissions grant no publication).
TEST_F(Security, DashboardCannotPublishModelUpdate) {
  constexpr int kDomain = 203;
  auto dash = Open(Secure(kDomain, dds::kDashIdentity));
  auto trainer = Open(Secure(kDomain, dds::kTrainerIdentity));
  ASSERT_TRUE(dash && trainer);
  auto forged = dash->MakeWriter<msg::ModelUpdate>();
  EXPECT_FALSE(forged.ok()) << "the dashboard's certificate created a ModelUpdate writer";
  auto models = trainer->MakeWriter<msg::ModelUpdate>();
  ASSERT_TRUE(models.ok()) << models.status().ToString();
  auto seen = dash->MakeReader<msg::ModelUpdate>();
  ASSERT_TRUE(seen.ok()) << seen.status().ToString();
  ASSERT_TRUE(models->Write(Model("zB")).ok());
  msg::ModelUpdate heard;
  dds::Reader<msg::ModelUpdate> reader = *seen;
  EXPECT_TRUE(Hears(reader, seconds(20), heard)) << "the dashboard must read what the trainer writes";
}

// Zone A's agent writes in zone A's partition only; zone B's partition and the trainer's
// topics are refused to it. What it writes in its own zone reaches the simulator.
TEST_F(Security, AgentWritesForItsOwnZoneOnly) {
  constexpr int kDomain = 204;
  auto a_as_b = Open(Secure(kDomain, dds::EdgeIdentity("zA"), {"zB"}));
  auto a = Open(Secure(kDomain, dds::EdgeIdentity("zA"), {"zA"}));
  auto sim = Open(Secure(kDomain, dds::kSimIdentity, {"zA", "zB"}));
  ASSERT_TRUE(a_as_b && a && sim);
  auto forged = a_as_b->MakeWriter<msg::Setpoint>();
  EXPECT_FALSE(forged.ok()) << "zone A's certificate created a Setpoint writer in zone B's partition";
  auto model = a->MakeWriter<msg::ModelUpdate>();
  EXPECT_FALSE(model.ok()) << "an agent's certificate created a ModelUpdate writer";
  auto own = a->MakeWriter<msg::Setpoint>();
  ASSERT_TRUE(own.ok()) << own.status().ToString();
  auto setpoints = *sim->MakeReader<msg::Setpoint>();
  ASSERT_TRUE(own->WaitForReaders(1, seconds(20)));
  msg::Setpoint sp;
  sp.zone_id("zA");
  sp.setpoint_c(21);
  ASSERT_TRUE(own->Write(sp).ok());
  msg::Setpoint heard;
  EXPECT_TRUE(Hears(setpoints, seconds(20), heard));
  EXPECT_EQ(heard.zone_id(), "zA");
}

// In its own partition, zone A's agent still cannot speak for zone B in a sample: the reader
// skips a sample whose zone_id is not among its writer's partitions (dds::WriterScopes).
TEST_F(Security, SampleForAnotherZoneIsSkipped) {
  constexpr int kDomain = 204;
  auto a = Open(Secure(kDomain, dds::EdgeIdentity("zA"), {"zA"}));
  auto sim = Open(Secure(kDomain, dds::kSimIdentity, {"zA", "zB"}));
  ASSERT_TRUE(a && sim);
  auto own = *a->MakeWriter<msg::Setpoint>();
  auto setpoints = *sim->MakeReader<msg::Setpoint>();
  ASSERT_TRUE(own.WaitForReaders(1, seconds(20)));
  msg::Setpoint forged;
  forged.zone_id("zB");
  forged.setpoint_c(30);
  msg::Setpoint genuine;
  genuine.zone_id("zA");
  genuine.setpoint_c(21);
  ASSERT_TRUE(own.Write(forged).ok());
  ASSERT_TRUE(own.Write(genuine).ok());
  msg::Setpoint heard;
  ASSERT_TRUE(Hears(setpoints, seconds(20), heard));
  EXPECT_EQ(heard.zone_id(), "zA") << "zone A's agent set zone B's set-point";
  EXPECT_FALSE(Hears(setpoints, seconds(1), heard)) << "a further sample arrived: " << heard.zone_id();
}

// Identities the house's CA does not vouch for, or whose permissions were changed, cannot join.
TEST_F(Security, BadIdentitiesAreRefused) {
  constexpr int kDomain = 205;
  for (const char* identity : {"expired", "tampered", "foreign"}) {
    auto node = dds::Node::Create(Secure(kDomain, identity));
    EXPECT_FALSE(node.ok()) << identity << " was accepted";
  }
  auto good = dds::Node::Create(Secure(kDomain, dds::kDashIdentity));
  EXPECT_TRUE(good.ok()) << good.status().ToString();
}

// Another house's complete PKI is self-consistent, so its participant starts, but it hears
// nothing of ours: authentication against our CA fails.
TEST_F(Security, AnotherHouseHearsNothing) {
  constexpr int kDomain = 205;
  auto trainer = Open(Secure(kDomain, dds::kTrainerIdentity));
  auto ours = Open(Secure(kDomain, dds::kDashIdentity));
  auto theirs = Open(Secure(kDomain, dds::kDashIdentity, {}, dir_.string() + "-other"));
  ASSERT_TRUE(trainer && ours && theirs);
  auto models = *trainer->MakeWriter<msg::ModelUpdate>();
  auto our_reader = *ours->MakeReader<msg::ModelUpdate>();
  auto their_reader = *theirs->MakeReader<msg::ModelUpdate>();
  ASSERT_TRUE(models.Write(Model("zA")).ok());
  msg::ModelUpdate heard;
  ASSERT_TRUE(Hears(our_reader, seconds(20), heard));
  EXPECT_FALSE(Hears(their_reader, seconds(2), heard)) << "another house's dashboard read our trainer";
}

// Zone A's agent reads its own zone's partition only: a reader in zone B's partition, or in
// every zone's, is refused to its certificate; in its own it hears the trainer.
TEST_F(Security, AgentReadsItsOwnZoneOnly) {
  constexpr int kDomain = 203;
  auto trainer = Open(Secure(kDomain, dds::kTrainerIdentity));
  dds::NodeOptions spy_options = Secure(kDomain, dds::EdgeIdentity("zA"), {"zA"});
  spy_options.read_partitions = {"zB"};
  auto spy = Open(spy_options);
  spy_options.read_partitions = {};  // "*"
  auto wide = Open(spy_options);
  auto a = Open(Secure(kDomain, dds::EdgeIdentity("zA"), {"zA"}));
  ASSERT_TRUE(trainer && spy && wide && a);
  EXPECT_FALSE(spy->MakeReader<msg::ModelUpdate>().ok()) << "zone A's certificate read models in zone B's partition";
  EXPECT_FALSE(wide->MakeReader<msg::ModelUpdate>().ok()) << "zone A's certificate read models in every partition";
  EXPECT_FALSE(a->MakeReader<msg::Transition>().ok()) << "an agent's certificate read other agents' transitions";
  auto own = a->MakeReader<msg::ModelUpdate>();
  ASSERT_TRUE(own.ok()) << own.status().ToString();
  auto models = *trainer->MakeWriter<msg::ModelUpdate>();
  ASSERT_TRUE(models.Write(Model("zA")).ok());
  msg::ModelUpdate heard;
  dds::Reader<msg::ModelUpdate> reader = *own;
  EXPECT_TRUE(Hears(reader, seconds(20), heard)) << "zone A's agent must hear the trainer in its own partition";
}

// Enrolment (make-pki.sh request / sign / install): the device makes its key, only its request
// goes to the gateway, only certificates and signed documents come back, and the enrolled agent
// is heard by the house's trainer. The device's folder never holds the CA's key, nor the
// gateway's the device's.
TEST_F(Security, AnEnrolledDeviceJoinsWithoutTheCaKey) {
  constexpr int kDomain = 204;
  const fs::path device = dir_.string() + "-device", bundle = dir_.string() + "-bundle";
  fs::remove_all(device);
  fs::remove_all(bundle);
  Run(MakePki() + " request " + device.string() + " zC");
  Run(MakePki() + " sign " + dir_.string() + " " + (device / "edge-zC.csr").string() + " " + bundle.string());
  EXPECT_FALSE(fs::exists(dir_ / "edge-zC" / "key.pem")) << "the device's key reached the gateway";
  EXPECT_FALSE(fs::exists(bundle / "edge-zC" / "key.pem"));
  Run(MakePki() + " install " + device.string() + " " + bundle.string());
  EXPECT_FALSE(fs::exists(device / "ca-private")) << "the CA's key reached the device";
  EXPECT_FALSE(fs::exists(device / "ca.key.pem"));
  EXPECT_NE(std::system((MakePki() + " install " + device.string() + " " + dir_.string() + " 2>/dev/null").c_str()), 0)
      << "install took a folder that holds the CA's key";
  auto trainer = Open(Secure(kDomain, dds::kTrainerIdentity));
  auto agent = Open(Secure(kDomain, dds::EdgeIdentity("zC"), {"zC"}, device.string()));
  ASSERT_TRUE(trainer && agent);
  auto states = *trainer->MakeReader<msg::ZoneState>();
  auto writer = *agent->MakeWriter<msg::ZoneState>();
  ASSERT_TRUE(writer.WaitForReaders(1, seconds(20))) << "the enrolled agent was not matched with the trainer";
  ASSERT_TRUE(writer.Write(State("zC")).ok());
  msg::ZoneState heard;
  EXPECT_TRUE(Hears(states, seconds(20), heard));
  EXPECT_EQ(heard.zone_id(), "zC");
  fs::remove_all(device);
  fs::remove_all(bundle);
}

// A revoked identity is refused by every participant that has the house's revocation list,
// though the revoked device still holds a valid-looking folder (copied before the revocation).
TEST_F(Security, ARevokedAgentIsRefused) {
  constexpr int kDomain = 205;
  const fs::path house = dir_.string() + "-revoking", stale = dir_.string() + "-stale";
  fs::remove_all(house);
  fs::remove_all(stale);
  Run(MakePki() + " " + house.string() + " zA zB");
  fs::copy(house, stale, fs::copy_options::recursive);
  Run(MakePki() + " revoke " + house.string() + " edge-zB");
  ASSERT_TRUE(fs::exists(house / dds::kRevocationListFile));
  auto trainer = Open(Secure(kDomain, dds::kTrainerIdentity, {}, house.string()));
  auto revoked = Open(Secure(kDomain, dds::EdgeIdentity("zB"), {"zB"}, stale.string()));
  auto kept = Open(Secure(kDomain, dds::EdgeIdentity("zA"), {"zA"}, stale.string()));
  ASSERT_TRUE(trainer && revoked && kept);
  auto states = *trainer->MakeReader<msg::ZoneState>();
  auto from_kept = *kept->MakeWriter<msg::ZoneState>();
  auto from_revoked = *revoked->MakeWriter<msg::ZoneState>();
  ASSERT_TRUE(from_kept.WaitForReaders(1, seconds(20))) << "an agent that was not revoked must still join";
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(from_revoked.Write(State("zB")).ok());
    std::this_thread::sleep_for(milliseconds(100));
  }
  ASSERT_TRUE(from_kept.Write(State("zA")).ok());
  msg::ZoneState heard;
  ASSERT_TRUE(Hears(states, seconds(20), heard));
  EXPECT_EQ(heard.zone_id(), "zA") << "the trainer heard the revoked agent";
  EXPECT_FALSE(Hears(states, seconds(1), heard)) << "a further sample arrived from " << heard.zone_id();
  EXPECT_EQ(from_revoked.MatchedReaders(), 0) << "the revoked agent was matched with the trainer";
  fs::remove_all(house);
  fs::remove_all(stale);
}

TEST(SecurityFiles, MissingFileIsNamed) {
  const fs::path dir = fs::temp_directory_path() / ("plugtherm_pki_missing_" + std::to_string(getpid()));
  fs::create_directories(dir / "dash");
  auto props = dds::SecurityProperties(dir.string(), "dash");
  ASSERT_FALSE(props.ok());
  EXPECT_NE(props.status().message().find("ca.cert.pem"), std::string::npos) << props.status().message();
  EXPECT_FALSE(dds::SecurityProperties(dir.string(), "../dash").ok());
  EXPECT_TRUE(dds::CheckSecurityDir("", "dash", "security").ok()) << "empty is security off";
  Status s = dds::CheckSecurityDir(dir.string(), "dash", "security");
  EXPECT_EQ(s.message().rfind("security: " + (dir / "ca.cert.pem").string() + " is missing", 0), 0u) << s.message();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace plugtherm
