// plugtherm-bench, distributed part (real processes over loopback DDS):
//   BM_StateToSetpoint/S  ZoneState published -> Setpoint received from a live plugtherm-edge,
//                       one round trip per iteration (manual time); median and p99 as counters;
//                       S = 1: with DDS-Security (deploy/security/make-pki.sh, encrypted topics)
//   BM_EdgeResidentMemory/S  VmRSS of that plugtherm-edge with its DDS entities
//   BM_LockstepZones/N  a lockstep day of N zones (trainer + N agents): zone-steps per second
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "core/dds/dds_node.h"
#include "core/dds/security.h"
#include "core/dds/topics.h"
#include "core/util/clock.h"
#include "zone_sim/distributed/child_process.h"
#include "zone_sim/distributed/distributed_run.h"
#include "zone_sim/weather/epw.h"

namespace plugtherm {
namespace {

struct LiveAgent {
  std::filesystem::path dir;
  std::unique_ptr<sim::distributed::ChildProcess> agent;
  std::unique_ptr<dds::Node> node;
  std::optional<dds::Writer<msg::ZoneState>> states;
  std::optional<dds::Reader<msg::Setpoint>> setpoints;
  int64_t step = 0;

  // secure: the agent and this side (as the simulator) with their identities of a fresh PKI.
  LiveAgent(int domain, bool secure) {
    dir = std::filesystem::temp_directory_path() / ("plugtherm_bench_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::vector<std::string> args{PLUGTHERM_EDGE_BIN, "--zone", "bench", "--domain", std::to_string(domain), "--state-dir",
                                  (dir / "edge").string(), "--lockstep"};
    dds::NodeOptions options{domain, "bench", ""};
    if (secure) {
      const std::string pki = (dir / "pki").string();
      if (std::system((std::string(PLUGTHERM_MAKE_PKI) + " " + pki + " bench >/dev/null").c_str()) != 0) std::abort();
      args.insert(args.end(), {"--security", pki});
      options.security_dir = pki;
      options.identity = dds::kSimIdentity;
      options.write_partitions = {"bench"};
    }
    agent = std::make_unique<sim::distributed::ChildProcess>("plugtherm-edge", args, (dir / "edge.log").string());
    if (!agent->Start().ok()) std::abort();
    node = std::move(dds::Node::Create(options)).value();
    states.emplace(*node->MakeWriter<msg::ZoneState>());
    setpoints.emplace(*node->MakeReader<msg::Setpoint>());
    states->WaitForReaders(1, std::chrono::seconds(20));
    while (setpoints->MatchedWriters() < 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ~LiveAgent() {
    agent->Stop();
    std::filesystem::remove_all(dir);
  }
  // One decision round trip; false on a 5 s timeout.
  bool RoundTrip() {
    msg::ZoneState s;
    s.zone_id("bench");
    s.step(++step);
    s.time_s(FromCivil(2021, 1, 4, 8, 0));  // same instant: no new day, no scheduled retrain
    s.outdoor_c(9);
    s.solar_w_m2(200);
    s.indoor_rh_pct(45);
    s.indoor_c(21.5);
    s.mean_radiant_c(NAN);
    s.energy_kwh(0.05);
    if (!states->Write(s).ok()) return false;
    msg::Setpoint sp;
    for (int i = 0; i < 5000; ++i) {
      setpoints->Wait(std::chrono::milliseconds(1));
      while (setpoints->Take(sp))
        if (sp.step() == step) return true;
    }
    return false;
  }
};

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

void BM_StateToSetpoint(benchmark::State& state) {
  const bool secure = state.range(0) == 1;
  LiveAgent live(secure ? 204 : 181, secure);
  for (int i = 0; i < 50; ++i) live.RoundTrip();  // warm up discovery and caches
  std::vector<double> samples;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!live.RoundTrip()) state.SkipWithError("no setpoint");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(s);
    samples.push_back(s * 1e6);
  }
  state.counters["median_us"] = Percentile(samples, 0.5);
  state.counters["p99_us"] = Percentile(samples, 0.99);
}
BENCHMARK(BM_StateToSetpoint)->Arg(0)->Arg(1)->UseManualTime()->Iterations(2000)->Unit(benchmark::kMicrosecond);

double RssMb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

void BM_EdgeResidentMemory(benchmark::State& state) {
  const bool secure = state.range(0) == 1;
  LiveAgent live(secure ? 205 : 182, secure);
  for (int i = 0; i < 200; ++i) live.RoundTrip();
  for (auto _ : state) benchmark::DoNotOptimize(live.RoundTrip());
  state.counters["rss_mb"] = RssMb(live.agent->pid());
}
BENCHMARK(BM_EdgeResidentMemory)->Arg(0)->Arg(1)->Iterations(10);

void BM_LockstepZones(benchmark::State& state) {
  static auto building = sim::building::LoadBuildingSpec(PLUGTHERM_BENCH_DATA_DIR "/buildings/athens_office.toml");
  static auto epw = sim::weather::ReadEpw(PLUGTHERM_BENCH_DATA_DIR "/weather/GRC_Athens.167160_IWEC.epw");
  static const sim::weather::WeatherSeries weather(*epw);
  double zone_steps = 0, seconds = 0;
  for (auto _ : state) {
    sim::experiment::RunOptions o;
    o.building = &*building;
    o.weather = &weather;
    o.season = sim::experiment::Season::kSummer;
    o.days = 1;
    o.zones = static_cast<int>(state.range(0));
    o.controller = *sim::controllers::ParseControllerSpec("nfq");
    sim::distributed::CosimOptions cosim;
    cosim.domain_id = 183;
    cosim.bin_dir = std::filesystem::path(PLUGTHERM_EDGE_BIN).parent_path().string();
    auto r = sim::distributed::RunDistributedSeason(o, cosim);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    zone_steps += static_cast<double>(r->zone_steps);
    seconds += r->stepping_seconds;
    state.SetIterationTime(r->stepping_seconds);
  }
  state.counters["zone_steps_per_s"] = zone_steps / seconds;
}
BENCHMARK(BM_LockstepZones)->Arg(16)->Arg(64)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace plugtherm
