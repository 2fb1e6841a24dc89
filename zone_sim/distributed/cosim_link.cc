#include "zone_sim/distributed/cosim_link.h"
#include "core/dds/security.h"
#include "core/util/console.h"

#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "core/dds/mqtt_house_json.h"
#include "core/dds/conversions.h"
#include "zone_sim/distributed/agent_controller_keys.h"

namespace plugtherm::sim::distributed {
namespace {

using Clock = std::chrono::steady_clock;

std::chrono::milliseconds Millis(double seconds) { return std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000)); }

// An agent holds its state dir's LOCK for its life. After a kill -9 of the simulator its agents
// stop only once they notice (one may be inside a retrain for seconds), so an agent started on
// --resume at once would be refused and restarted until they have gone, and a bounded restart
// budget would give up: wait for them here instead, bounded.
Status AwaitStateDirFree(const std::string& dir, std::chrono::seconds limit) {
  const std::string path = dir + "/LOCK";
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::Ok();  // no agent has used it yet
  const auto deadline = Clock::now() + limit;
  bool told = false;
  while (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (Clock::now() > deadline) {
      close(fd);
      return Status::IoError(fmt::format("co-simulation: state dir {} is still in use by another plugtherm-edge after {} s",
                                         dir, limit.count()));
    }
    if (!told) fmt::print(stderr, "co-simulation: waiting for the previous agent on {} to stop\n", dir);
    told = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  close(fd);  // releases the probe's lock
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<CosimLink>> CosimLink::Start(const CosimOptions& options, const std::vector<AgentLaunch>& agents) {
  CosimOptions o = options;
  // 1..99: never a test's domain (tests/meta/test_domains.sh), so a run beside ctest meets none.
  if (o.domain_id < 0) o.domain_id = 1 + static_cast<int>(getpid() % 99);
  if (o.state_dir.empty()) {
    // A folder of its own: a pid is reused, and an earlier run's folder (kept, with its books)
    // would be refused as holding a run.
    std::string dir = fmt::format("/tmp/plugtherm-cosim-{}-XXXXXX", getpid());
    if (mkdtemp(dir.data()) == nullptr) return Status::IoError(fmt::format("co-simulation: cannot make {}: {}", dir, std::strerror(errno)));
    o.state_dir = dir;
  }
  if (Status s = ClaimStateDir(o); !s.ok()) return s;
  std::unique_ptr<CosimLink> link(new CosimLink(o));

  std::vector<std::string> zones;
  for (const AgentLaunch& a : agents) zones.push_back(a.zone_id);
  auto node = dds::Node::Create({o.domain_id, "plugtherm-sim", "", o.security_dir, dds::kSimIdentity, zones});
  if (!node.ok()) return node.status();
  link->node_ = std::move(node).value();
  auto states = link->node_->MakeWriter<msg::ZoneState>();
  auto setpoints = link->node_->MakeReader<msg::Setpoint>();
  auto status = link->node_->MakeReader<msg::AgentStatus>();
  auto marks = link->node_->MakeReader<msg::BookWatermark>();
  for (const Status& s : {states.status(), setpoints.status(), status.status(), marks.status()})
    if (!s.ok()) return s;
  link->watermarks_ = *marks;
  link->states_ = *states;
  link->setpoints_ = *setpoints;
  link->status_ = *status;

  if (!o.mqtt_url.empty()) {
    auto broker = edge::mqtt::ParseBrokerUrl(o.mqtt_url);
    if (!broker.ok()) return broker.status();
    edge::mqtt::ClientOptions options;
    options.broker = *broker;
    options.client_id = fmt::format("plugtherm-sim-{}", getpid());
    auto client = edge::mqtt::Client::Start(options);
    if (!client.ok()) return client.status();
    link->mqtt_ = std::move(client).value();
    // The client subscribes again on every connect, so a subscribe that fails now is retried there.
    for (const AgentLaunch& a : agents) (void)link->mqtt_->Subscribe(dds::MqttSetpointTopic(a.zone_id));
  }

  if (Status s = link->StartTrainers(agents); !s.ok()) return s;
  const std::string domain = std::to_string(o.domain_id);
  for (const AgentLaunch& a : agents) {
    if (Status s = AwaitStateDirFree(o.state_dir + "/" + a.zone_id, std::chrono::seconds(30)); !s.ok()) return s;
    std::vector<std::string> agent_args{o.bin_dir + "/plugtherm-edge", "--zone", a.zone_id, "--domain", domain, "--state-dir",
                                        o.state_dir + "/" + a.zone_id, "--trainer", "remote", "--remote-timeout",
                                        fmt::format("{}", o.remote_timeout_s), "--tradeoff", fmt::format("{}", a.config.tradeoff),
                                        "--seed", std::to_string(a.config.seed), "--occupancy",
                                        a.config.occupancy.ToString(), "--precondition-hours",
                                        std::to_string(a.config.precondition_hours), "--lockstep", "--exit-with-parent",
                                        "--controller", control::ToString(a.config.variant)};
    auto config_file = link->AgentConfigFile(a.zone_id, a.config.comfort);
    if (!config_file.ok()) return config_file.status();
    agent_args.insert(agent_args.end(), {"--config", *config_file});
    if (!o.security_dir.empty()) agent_args.insert(agent_args.end(), {"--security", o.security_dir});
    auto child = link->MakeChild(a.zone_id, "plugtherm-edge " + a.zone_id, agent_args);
    if (Status s = child->Start(); !s.ok()) return s;
    link->agents_[a.zone_id] = std::move(child);
  }
  // Every agent reads ZoneState and writes Setpoint and AgentStatus once it is up.
  const int n = static_cast<int>(agents.size());
  // Discovery grows with the participants: on a LAN of 64 hosts and 2 cores it took 30 s and more.
  const auto limit = std::chrono::seconds(30 + n);
  const auto deadline = Clock::now() + limit;
  while (link->states_->MatchedReaders() < n || link->setpoints_->MatchedWriters() < n) {
    if (Clock::now() > deadline)
      return Status::Internal(fmt::format("co-simulation: only {} of {} agents matched within {} s (logs in {})",
                                          link->states_->MatchedReaders(), n, limit.count(), o.state_dir));
    if (Status s = link->Supervise(); !s.ok()) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return link;
}

Status CosimLink::StartTrainers(const std::vector<AgentLaunch>& agents) {
  const CosimOptions& o = options_;
  if (o.trainers < 1 || o.trainers > kMaxCosimTrainers)
    return Status::InvalidArgument(fmt::format("co-simulation: trainers = {} outside 1..{}", o.trainers, kMaxCosimTrainers));
  for (int i = 0; i < o.trainers; ++i) {
    const std::string child = o.trainers == 1 ? "trainer" : fmt::format("trainer{}", i);
    std::vector<std::string> args{o.bin_dir + "/plugtherm-trainer", "--domain", std::to_string(o.domain_id), "--state-dir",
                                  o.state_dir + "/" + child, "--exit-with-parent"};
    if (o.trainers > 1) args.insert(args.end(), {"--id", child});
    if (!o.security_dir.empty()) args.insert(args.end(), {"--security", o.security_dir});
    if (!o.controller_config_file.empty()) args.insert(args.end(), {"--controller-config", o.controller_config_file});
    if (!agents.empty()) args.insert(args.end(), {"--controller", control::ToString(agents.front().config.variant)});
    trainers_.push_back(MakeChild(child, o.trainers == 1 ? "plugtherm-trainer" : "plugtherm-trainer " + child, args));
    if (Status s = trainers_.back()->Start(); !s.ok()) return s;
  }
  return Status::Ok();
}

std::unique_ptr<ChildProcess> CosimLink::MakeChild(const std::string& child, const std::string& name,
                                                   std::vector<std::string> argv) const {
  std::vector<std::string> words;
  std::istringstream prefix(options_.child_prefix);
  for (std::string w; prefix >> w;) {
    for (size_t at; (at = w.find("{child}")) != std::string::npos;) w.replace(at, 7, child);
    words.push_back(w);
  }
  argv.insert(argv.begin(), words.begin(), words.end());
  return std::make_unique<ChildProcess>(name, std::move(argv), options_.state_dir + "/" + child + ".log");
}

Status CosimLink::ClaimStateDir(const CosimOptions& o) {
  namespace fs = std::filesystem;
  const fs::path manifest = fs::path(o.state_dir) / "run-manifest.txt";
  std::error_code ec;
  const bool holds_files = fs::exists(o.state_dir, ec) && !fs::is_empty(o.state_dir, ec);
  if (fs::exists(manifest, ec)) {
    std::ifstream in(manifest);
    const std::string held{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!o.resume)
      return Status::InvalidArgument(fmt::format(
          "co-simulation: state dir {} already holds a run; give --resume to continue it, or another --state-dir",
          o.state_dir));
    if (held != o.run_manifest)
      return Status::InvalidArgument(fmt::format(
          "co-simulation: --resume: state dir {} holds a run of other arguments:\n{}not:\n{}", o.state_dir, held,
          o.run_manifest));
    return Status::Ok();
  }
  if (o.resume) return Status::InvalidArgument(fmt::format("co-simulation: --resume: state dir {} holds no run", o.state_dir));
  if (holds_files)
    return Status::InvalidArgument(fmt::format("co-simulation: state dir {} is not empty and holds no run manifest; "
                                               "give an empty or new --state-dir",
                                               o.state_dir));
  fs::create_directories(o.state_dir, ec);
  if (ec) return Status::IoError(fmt::format("co-simulation: cannot create {}: {}", o.state_dir, ec.message()));
  std::ofstream out(manifest);
  out << o.run_manifest;
  out.close();
  if (!out) return Status::IoError(fmt::format("co-simulation: cannot write {}", manifest.string()));
  return Status::Ok();
}

CosimLink::~CosimLink() {
  for (auto& [zone, a] : agents_) a->Stop();
  for (auto& t : trainers_) t->Stop();
}

int CosimLink::restarts() const {
  int n = 0;
  for (const auto& t : trainers_) n += t->restarts();
  for (const auto& [zone, a] : agents_) n += a->restarts();
  return n;
}

Status CosimLink::Supervise() {
  if (!failure_.ok()) return failure_;
  for (auto& t : trainers_)
    if (failure_.ok()) failure_ = t->Supervise();
  for (auto& [zone, a] : agents_)
    if (failure_.ok()) failure_ = a->Supervise();
  if (!failure_.ok()) failure_ = Status::Internal("co-simulation stopped: " + failure_.message());
  return failure_;
}

Result<std::string> CosimLink::AgentConfigFile(const std::string& zone_id, const control::ComfortAssumptions& comfort) const {
  std::string user;
  if (!options_.controller_config_file.empty()) {
    std::ifstream in(options_.controller_config_file);
    if (!in) return Status::IoError(fmt::format("co-simulation: cannot read {}", options_.controller_config_file));
    user.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto keys = AgentControllerKeys(user, options_.controller_config_file, comfort);
  if (!keys.ok()) return keys.status();
  std::string text = std::move(keys).value();
  if (options_.mqtt_url.empty()) return WriteAgentConfig(zone_id, text);
  if (options_.no_energy_meter)
    text += fmt::format("\n[device]\nrunning_topic = \"{}\"\nrunning_field = \"{}\"\ntime_field = \"{}\"\nrated_power_w = {}\n",
                        dds::MqttDeviceTopic(zone_id), dds::kMqttDeviceRunningField, dds::kMqttDeviceTimeField,
                        options_.device_rated_power_w);
  text += fmt::format("\n[mqtt]\nurl = \"{}\"\nclient_id = \"plugtherm-edge-{}-{}\"\n[readings]\nzone_state_topic = \"{}\"\n"
                      "[setpoint.mqtt]\ntopic = \"{}\"\npayload = '{}'\n",
                      options_.mqtt_url, zone_id, getpid(), dds::MqttStateTopic(zone_id), dds::MqttSetpointTopic(zone_id),
                      dds::kMqttSetpointTemplate);
  return WriteAgentConfig(zone_id, text);
}

Result<std::string> CosimLink::WriteAgentConfig(const std::string& zone_id, const std::string& text) const {
  const std::string path = options_.state_dir + "/" + zone_id + ".toml";
  std::ofstream out(path);
  out << text;
  if (!out) return Status::IoError(fmt::format("co-simulation: cannot write {}", path));
  return path;
}

void CosimLink::SendState(const msg::ZoneState& state) {
  // Not connected yet, lost, or refused by the writer: the resend in AwaitSetpoint says it again
  // each second until the set-point comes, so a failure here is deliberately not an error.
  if (mqtt_)
    (void)mqtt_->Publish(dds::MqttStateTopic(state.zone_id()), dds::ZoneStateToJson(state), false);
  else
    (void)states_->Write(state);
}

Status CosimLink::PublishState(const msg::ZoneState& state, double device_running_s, bool cooling) {
  msg::ZoneState sent = state;
  if (options_.no_energy_meter) {
    auto before = last_state_.find(state.zone_id());
    const double from_s = static_cast<double>(before == last_state_.end() ? state.time_s() : before->second.time_s());
    SendDeviceRun(state.zone_id(), from_s, device_running_s, cooling);
    sent.energy_kwh(std::nan(""));
  }
  last_state_[state.zone_id()] = sent;
  SendState(sent);
  return Status::Ok();
}

void CosimLink::SendDeviceRun(const std::string& zone_id, double from_s, double running_s, bool cooling) {
  // Before the state they precede, on the same connection: the agent has them when it steps.
  const std::string topic = dds::MqttDeviceTopic(zone_id);
  if (running_s > 0) (void)mqtt_->Publish(topic, dds::DeviceReportToJson(cooling ? "cool" : "heat", from_s), false);
  (void)mqtt_->Publish(topic, dds::DeviceReportToJson("idle", from_s + running_s), false);
}

void CosimLink::WaitForSetpoints() {
  if (mqtt_) mqtt_->Wait(std::chrono::milliseconds(20));
  else setpoints_->Wait(std::chrono::milliseconds(20));
}

void CosimLink::DrainSetpoints() {
  if (mqtt_) {
    edge::mqtt::Event e;
    while (mqtt_->Take(e)) {
      if (e.kind != edge::mqtt::Event::Kind::kMessage) continue;
      for (const auto& [zone, agent] : agents_) {
        if (e.topic != dds::MqttSetpointTopic(zone)) continue;
        auto sp = dds::SetpointFromJson(e.payload, zone);
        if (sp.ok() && !Refused(dds::CheckReceived(*sp))) setpoints_heard_[zone][sp->step()] = *sp;
      }
    }
    return;
  }
  msg::Setpoint s;
  while (setpoints_->Take(s)) {
    if (Refused(dds::CheckReceived(s))) continue;
    setpoints_heard_[s.zone_id()][s.step()] = s;
  }
}

void CosimLink::DrainStatus() {
  msg::AgentStatus s;
  while (status_->Take(s))
    if (!Refused(dds::CheckReceived(s))) latest_status_[s.zone_id()] = s;
}

bool CosimLink::Refused(const Status& s) {
  if (s.ok()) return false;
  ++refused_;
  fmt::print(stderr, "co-simulation: refused {}\n", s.message());
  return true;
}

std::optional<msg::Setpoint> CosimLink::AwaitSetpoint(const std::string& zone_id, int64_t step) {
  const auto start = Clock::now();
  auto last_resend = start;
  while (Clock::now() - start < Millis(options_.setpoint_timeout_s)) {
    if (!Supervise().ok()) return std::nullopt;  // the run stops; RunSeason reports status()
    DrainSetpoints();
    auto& heard = setpoints_heard_[zone_id];
    if (auto it = heard.find(step); it != heard.end()) {
      const msg::Setpoint answer = it->second;
      heard.erase(heard.begin(), std::next(it));
      return answer;
    }
    // A restarted agent missed the state; say it again (agents answer each step once).
    if (Clock::now() - last_resend > std::chrono::seconds(1)) {
      if (auto s = last_state_.find(zone_id); s != last_state_.end()) SendState(s->second);  // again in 1 s
      last_resend = Clock::now();
    }
    WaitForSetpoints();
  }
  ++misses_;
  return std::nullopt;
}

void CosimLink::Drain() {
  const auto deadline = Clock::now() + std::chrono::seconds(15);
  while (Clock::now() < deadline) {
    DrainStatus();
    msg::BookWatermark w;
    while (watermarks_->Take(w))
      if (!Refused(dds::CheckReceived(w))) watermark_[w.zone_id()] = w.contiguous_seq();
    bool done = true;
    for (const auto& [zone, agent] : agents_) {
      auto st = latest_status_.find(zone);
      if (st != latest_status_.end() && watermark_[zone] < st->second.book_seq()) done = false;
    }
    if (!Supervise().ok()) return;
    bool failing = false;
    for (const auto& t : trainers_) failing = failing || t->Failing();
    for (const auto& [zone, agent] : agents_) failing = failing || agent->Failing();
    if (done && !failing) return;
    watermarks_->Wait(std::chrono::milliseconds(50));
  }
  PrintErr("co-simulation: the trainer's book did not catch up within 15 s\n");
}

std::optional<msg::AgentStatus> CosimLink::AwaitStatus(const std::string& zone_id, int64_t step) {
  const auto start = Clock::now();
  while (Clock::now() - start < std::chrono::seconds(10) && failure_.ok()) {
    DrainStatus();
    auto it = latest_status_.find(zone_id);
    if (it != latest_status_.end() && it->second.step() >= step) return it->second;
    (void)Supervise();  // an agent that died after its last answer reports its status once restarted
    status_->Wait(std::chrono::milliseconds(20));
  }
  auto it = latest_status_.find(zone_id);
  if (it != latest_status_.end()) return it->second;
  return std::nullopt;
}

}  // namespace plugtherm::sim::distributed
