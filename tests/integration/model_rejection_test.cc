// A real plugtherm-edge process on loopback, fed by this test over DDS. A model comes only as the
// answer to the agent's own request: with the embedded trainer nothing on the network installs
// one; with a remote trainer an unsolicited model, an answer to another request, a version jump
// and forged or corrupt answers (NaN weights, wrong shape, bad checksum) are refused, counted and
// logged with their writer, the last good model stays, and the agent keeps answering, also
// through a NaN reading, always within its set-point bounds. Every model the agent installs and
// its counters survive a kill -9; a trainer with other learning settings refuses at once.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>
#include <zlib.h>

#include "core/dds/conversions.h"
#include "core/dds/dds_node.h"
#include "core/learning/q_model_codec.h"
#include "core/control/decision_cycle.h"
#include "core/util/clock.h"
#include "zone_sim/distributed/child_process.h"

namespace plugtherm {
namespace {

constexpr int kDomain = 174;
constexpr char kZone[] = "forge-zone";

class ModelRejection : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("plugtherm_forge_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    Launch({"--trainer", "embedded"});
    node_ = std::move(dds::Node::Create({kDomain, "forger", ""})).value();
    states_.emplace(*node_->MakeWriter<msg::ZoneState>());
    models_.emplace(*node_->MakeWriter<msg::ModelUpdate>());
    setpoints_.emplace(*node_->MakeReader<msg::Setpoint>());
    status_.emplace(*node_->MakeReader<msg::AgentStatus>());
    requests_.emplace(*node_->MakeReader<msg::TrainRequest>());
    ASSERT_TRUE(states_->WaitForReaders(1, std::chrono::seconds(20)));
  }
  void TearDown() override {
    agent_->Stop();
    if (trainer_) trainer_->Stop();
    std::filesystem::remove_all(dir_);
  }

  // (Re)starts the agent on a fresh state directory with `extra` flags.
  void Launch(const std::vector<std::string>& extra) {
    if (agent_) agent_->Stop();
    std::filesystem::remove_all(dir_ / "edge");
    std::vector<std::string> args{PLUGTHERM_EDGE_BIN, "--zone", kZone, "--domain", std::to_string(kDomain), "--state-dir",
                                  (dir_ / "edge").string(), "--lockstep"};
    args.insert(args.end(), extra.begin(), extra.end());
    agent_ = std::make_unique<sim::distributed::ChildProcess>("plugtherm-edge", args, (dir_ / "edge.log").string());
    ASSERT_TRUE(agent_->Start().ok());
  }

  void StartTrainer(const std::string& name, const std::vector<std::string>& extra) {
    // Refusals are volatile: one written before the agent has matched the trainer is lost and
    // the agent waits out its timeout. The test's own reader of them sees a trainer come and go
    // about when the agent does, so it paces the starts (a fixed sleep flaked under load).
    if (!trainer_refusals_) trainer_refusals_.emplace(*node_->MakeReader<msg::TrainRefusal>());
    if (trainer_) trainer_->Stop();
    WaitForTrainerWriters(0);
    std::vector<std::string> args{PLUGTHERM_TRAINER_BIN, "--domain", std::to_string(kDomain), "--state-dir",
                                  (dir_ / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    trainer_ = std::make_unique<sim::distributed::ChildProcess>("plugtherm-trainer", args, (dir_ / (name + ".log")).string());
    ASSERT_TRUE(trainer_->Start().ok());
    // Its writers exist once it names its digest; a request sent before it matches is lost.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (Slurp(dir_ / (name + ".log")).find("serving learning configuration digest") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    WaitForTrainerWriters(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  void WaitForTrainerWriters(int n) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (trainer_refusals_->MatchedWriters() != n && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_EQ(trainer_refusals_->MatchedWriters(), n);
  }

  static std::string Slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  // Enough transitions on one day (13, the minimum is 12), then the next day's first step: the
  // agent retrains. Returns that step's status.
  msg::AgentStatus StepUntilRetrain(int64_t& step) {
    for (int i = 0; i < 14; ++i) StepAgent(step++);
    step += 144;
    return StepAgent(step++);
  }

  void KillAndRestartAgent() {
    kill(agent_->pid(), SIGKILL);
    for (int i = 0; i < 200 && agent_->restarts() == 0; ++i) {
      agent_->CheckAlive(true);  // reaps the dead agent and starts it again
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_EQ(agent_->restarts(), 1);
  }

  // Sends the state of `step` (10-minute steps from 1 Jan 08:00) and returns the agent's status.
  msg::AgentStatus StepAgent(int64_t step, double indoor_c = 21.5) {
    msg::ZoneState s;
    s.zone_id(kZone);
    s.step(step);
    s.time_s(FromCivil(2021, 1, 4, 8, 0) + step * 600);
    s.outdoor_c(9);
    s.solar_w_m2(250);
    s.indoor_rh_pct(45);
    s.indoor_c(indoor_c);
    s.mean_radiant_c(NAN);
    s.energy_kwh(0.05);
    EXPECT_TRUE(states_->Write(s).ok());
    msg::AgentStatus st;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    auto resend = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() < deadline) {
      // A (re)starting agent may not have matched yet; it answers each step once.
      if (std::chrono::steady_clock::now() - resend > std::chrono::milliseconds(500)) {
        EXPECT_TRUE(states_->Write(s).ok());
        resend = std::chrono::steady_clock::now();
      }
      status_->Wait(std::chrono::milliseconds(20));
      while (status_->Take(st))
        if (st.step() == step) {
          msg::Setpoint sp;
          while (setpoints_->Take(sp)) last_setpoint_ = sp;
          return st;
        }
    }
    ADD_FAILURE() << "no status for step " << step;
    return st;
  }

  // An update that answers no request.
  static msg::ModelUpdate Update(uint64_t version, std::vector<uint8_t> bytes, const std::string& zone = kZone) {
    return dds::ToMessage(storage::StoredModel{zone, version, 0, std::move(bytes)}, 0);
  }
  // The answer a trainer gives to `r`.
  static msg::ModelUpdate Answer(const msg::TrainRequest& r, std::vector<uint8_t> bytes) {
    return dds::ToMessage(storage::StoredModel{kZone, r.base_version() + 1, r.up_to_seq(), std::move(bytes)}, r.request_id());
  }
  // Plays the trainer for the agent's next request: sends each of `forged(r)` once the agent has
  // refused the one before (updates are latched, one per zone), then the true answer.
  std::thread PlayTrainer(std::function<std::vector<msg::ModelUpdate>(const msg::TrainRequest&)> forged) {
    return std::thread([this, forged] {
      msg::TrainRequest r;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
      while (!requests_->Take(r) && std::chrono::steady_clock::now() < deadline) requests_->Wait(std::chrono::milliseconds(20));
      const size_t before = Refusals();
      size_t sent = 0;
      for (const msg::ModelUpdate& u : forged(r)) {
        EXPECT_TRUE(models_->Write(u).ok());
        ++sent;
        while (Refusals() < before + sent && std::chrono::steady_clock::now() < deadline)
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      EXPECT_TRUE(models_->Write(Answer(r, ValidModel(10))).ok());
    });
  }
  // How many models the agent's log says it refused.
  size_t Refusals() const {
    const std::string log = Slurp(dir_ / "edge.log");
    size_t n = 0;
    for (size_t at = log.find("refused model update"); at != std::string::npos; at = log.find("refused model update", at + 1)) ++n;
    return n;
  }

  // A model of the network a default plugtherm-edge runs (the nfq controller's).
  static std::vector<uint8_t> ValidModel(uint64_t seed) {
    learning::QModel m(control::PresetConfig(control::ControllerVariant::kNfq).network);
    Random rng(seed);
    m.mlp().InitializeRandom(rng);
    return learning::EncodeQModel(m);
  }
  static void Reseal(std::vector<uint8_t>& b) {
    const uint32_t crc = static_cast<uint32_t>(crc32(0L, b.data(), static_cast<uInt>(b.size() - 4)));
    std::memcpy(b.data() + b.size() - 4, &crc, 4);
  }

  std::filesystem::path dir_;
  std::unique_ptr<sim::distributed::ChildProcess> agent_;
  std::unique_ptr<sim::distributed::ChildProcess> trainer_;
  std::unique_ptr<dds::Node> node_;
  std::optional<dds::Writer<msg::ZoneState>> states_;
  std::optional<dds::Writer<msg::ModelUpdate>> models_;
  std::optional<dds::Reader<msg::TrainRequest>> requests_;
  std::optional<dds::Reader<msg::TrainRefusal>> trainer_refusals_;
  std::optional<dds::Reader<msg::Setpoint>> setpoints_;
  std::optional<dds::Reader<msg::AgentStatus>> status_;
  msg::Setpoint last_setpoint_;
};

// With its own trainer the agent reads no ModelUpdate: a valid model for its zone, pushed by
// any participant, is never installed (it was at once, version 999, before).
TEST_F(ModelRejection, AnAgentWithItsOwnTrainerTakesNoModelFromTheNetwork) {
  int64_t step = 1;
  EXPECT_EQ(StepAgent(step++).model_version(), 0u);
  ASSERT_TRUE(models_->Write(Update(999, ValidModel(1))).ok());
  msg::AgentStatus st;
  for (int i = 0; i < 20; ++i) st = StepAgent(step++);
  EXPECT_EQ(st.model_version(), 0u) << "an unsolicited model was installed";
  EXPECT_EQ(models_->MatchedReaders(), 0) << "the agent reads ModelUpdate with an embedded trainer";
}

TEST_F(ModelRejection, ForgedUpdatesAreRefusedAndTheLastGoodModelStays) {
  Launch({"--trainer", "remote", "--remote-timeout", "30"});
  ASSERT_TRUE(models_->WaitForReaders(1, std::chrono::seconds(20)));
  int64_t step = 1;
  EXPECT_EQ(StepAgent(step++).model_version(), 0u);
  // Unasked, between steps: refused and counted, whatever its version.
  ASSERT_TRUE(models_->Write(Update(999, ValidModel(1))).ok());
  msg::AgentStatus st = StepAgent(step++);
  for (int tries = 0; tries < 50 && st.rejected_models() < 1; ++tries) st = StepAgent(step++);
  EXPECT_EQ(st.rejected_models(), 1u);
  EXPECT_EQ(st.model_version(), 0u) << "an unsolicited model was installed";

  std::thread trainer = PlayTrainer([](const msg::TrainRequest& r) {
    std::vector<msg::ModelUpdate> forged;
    msg::ModelUpdate jump = Answer(r, ValidModel(2));
    jump.version(r.base_version() + 1000);  // would lock later models out
    forged.push_back(jump);
    msg::ModelUpdate other = Answer(r, ValidModel(3));
    other.request_id(r.request_id() + 1);  // not the open request
    forged.push_back(other);
    forged.push_back(Update(r.base_version() + 1, ValidModel(4)));  // unasked, during the retrain
    auto nan = ValidModel(5);
    const float bad = NAN;
    std::memcpy(nan.data() + nan.size() - 8, &bad, 4);
    Reseal(nan);
    forged.push_back(Answer(r, nan));
    learning::QModel wide(learning::MlpShape{4, {20, 20}, 3});
    forged.push_back(Answer(r, learning::EncodeQModel(wide)));
    auto flipped = ValidModel(6);
    flipped[flipped.size() / 2] ^= 0x10;
    forged.push_back(Answer(r, flipped));
    return forged;
  });
  st = StepUntilRetrain(step);
  trainer.join();
  EXPECT_EQ(st.rejected_models(), 7u);
  EXPECT_EQ(st.remote_answered(), 1);
  EXPECT_EQ(st.remote_fallbacks(), 0);
  EXPECT_EQ(st.model_version(), 1u) << "the true answer is the retrain's model";
  const std::string log = Slurp(dir_ / "edge.log");
  EXPECT_NE(log.find("the answer to request 1 is version 1 (from writer "), std::string::npos) << log;
  EXPECT_NE(log.find("not this agent's open request 1"), std::string::npos) << log;
  EXPECT_NE(log.find("warning: DDS-Security is off"), std::string::npos) << log;
  for (int i = 0; i < 5; ++i) st = StepAgent(step++);
  EXPECT_EQ(st.model_version(), 1u);
  EXPECT_EQ(last_setpoint_.step(), step - 1) << "the agent kept deciding";
  EXPECT_GE(last_setpoint_.setpoint_c(), 20.0);
  EXPECT_LE(last_setpoint_.setpoint_c(), 27.0);

  // A NaN reading: hold, flagged, within bounds, no crash.
  st = StepAgent(step++, NAN);
  EXPECT_TRUE(st.holding());
  EXPECT_EQ(st.rejected_readings(), 1u);
  EXPECT_GE(last_setpoint_.setpoint_c(), 20.0);
  EXPECT_LE(last_setpoint_.setpoint_c(), 27.0);
  st = StepAgent(step++);
  EXPECT_FALSE(st.holding());
  EXPECT_TRUE(agent_->CheckAlive(false));
}

TEST_F(ModelRejection, RestartedAgentResumesFromItsBookAndModel) {
  Launch({"--trainer", "remote", "--remote-timeout", "30"});
  int64_t step = 1;
  std::thread trainer = PlayTrainer([](const msg::TrainRequest&) { return std::vector<msg::ModelUpdate>(); });
  StepUntilRetrain(step);
  trainer.join();
  for (int i = 0; i < 10; ++i) StepAgent(step++);
  msg::AgentStatus before = StepAgent(step++);
  ASSERT_EQ(before.model_version(), 1u);
  ASSERT_EQ(before.remote_answered(), 1);
  ASSERT_GT(before.book_seq(), 5);
  KillAndRestartAgent();
  const msg::AgentStatus after = StepAgent(step + 5);
  EXPECT_EQ(after.model_version(), 1u) << "the restarted agent lost the trainer's model";
  EXPECT_EQ(after.remote_answered(), 1);
  EXPECT_EQ(after.retrains(), before.retrains());
  EXPECT_EQ(after.book_seq(), before.book_seq());  // nothing lost; the pending step is not replayed
  const msg::AgentStatus next = StepAgent(step + 6);
  EXPECT_EQ(next.book_seq(), before.book_seq() + 1);
}

// The embedded trainer's model is saved like a received one, so a restart resumes it.
TEST_F(ModelRejection, OwnRetrainIsSavedAndResumedAfterKill) {
  int64_t step = 1;
  const msg::AgentStatus retrained = StepUntilRetrain(step);
  ASSERT_GE(retrained.retrains(), 1);
  ASSERT_EQ(retrained.model_version(), static_cast<uint64_t>(retrained.retrains()));
  KillAndRestartAgent();
  // It resumes its whole state: the same day, so no second retrain, and its counters.
  const msg::AgentStatus after = StepAgent(step + 5);
  EXPECT_EQ(after.model_version(), retrained.model_version()) << "the restarted agent lost its own retrain";
  EXPECT_EQ(after.retrains(), retrained.retrains());
}

// No trainer on the domain: the agent trains locally after its timeout, counts it, and keeps it.
TEST_F(ModelRejection, FallbackRetrainIsCountedSavedAndResumed) {
  Launch({"--trainer", "remote", "--remote-timeout", "0.5"});
  int64_t step = 1;
  const msg::AgentStatus retrained = StepUntilRetrain(step);
  ASSERT_GE(retrained.retrains(), 1);
  ASSERT_EQ(retrained.model_version(), static_cast<uint64_t>(retrained.retrains()));
  EXPECT_EQ(retrained.remote_fallbacks(), retrained.retrains());
  EXPECT_EQ(retrained.remote_answered(), 0);
  EXPECT_EQ(retrained.remote_refused(), 0);
  KillAndRestartAgent();
  const msg::AgentStatus after = StepAgent(step + 5);
  EXPECT_EQ(after.model_version(), retrained.model_version()) << "the restarted agent lost its fallback retrain";
  EXPECT_EQ(after.remote_fallbacks(), retrained.remote_fallbacks());
}

// A trainer with the agent's settings answers; one with other NFQ settings refuses by name, and
// the agent trains locally at once instead of waiting out its 30 s timeout.
TEST_F(ModelRejection, TrainerAnswersItsOwnConfigAndRefusesAnother) {
  std::ofstream(dir_ / "other.toml") << "nfq_iterations = 4\n";
  StartTrainer("trainer", {});
  Launch({"--trainer", "remote", "--remote-timeout", "30"});
  int64_t step = 1;
  msg::AgentStatus st = StepUntilRetrain(step);
  ASSERT_GE(st.retrains(), 1);
  EXPECT_EQ(st.remote_answered(), st.retrains());
  EXPECT_EQ(st.remote_fallbacks(), 0);
  const int64_t answered = st.remote_answered();

  StartTrainer("other-trainer", {"--controller-config", (dir_ / "other.toml").string()});
  const auto start = std::chrono::steady_clock::now();
  step += 144;  // the next day's first step retrains again
  st = StepAgent(step++);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15)) << "the agent waited for its timeout:\n" << Slurp(dir_ / "edge.log") << Slurp(dir_ / "other-trainer.log");
  EXPECT_EQ(st.model_version(), static_cast<uint64_t>(answered) + 1);
  EXPECT_EQ(st.remote_answered(), answered);
  EXPECT_EQ(st.remote_refused(), 1);
  EXPECT_EQ(st.remote_fallbacks(), 1);
  const std::string text = Slurp(dir_ / "other-trainer.log");
  EXPECT_NE(text.find("of zone forge-zone refused: its learning configuration digest"), std::string::npos) << text;
}

}  // namespace
}  // namespace plugtherm
