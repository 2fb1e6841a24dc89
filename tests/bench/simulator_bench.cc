// plugtherm-bench, simulator part:
//   BM_YearOfRbcSteps   one zone, a whole year of 10-minute steps under a fixed set-point
//   BM_SeasonNfq        a 90-day winter on athens_office with the product's learning controller (tr 0.5)
//   BM_SeasonNfqPaper   the same with the paper's controller
//   BM_SeasonOracle     the same season under the MPC oracle
//   BM_SeasonZones/N    the nfq season on N zones side by side (shared walls: lockstep) on every
//                       core; real time, zone-steps per second and peak RSS per zone
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <thread>

#include "zone_sim/experiment/season_run.h"
#include "zone_sim/weather/epw.h"
#include "zone_sim/zone/drivers.h"
#include "zone_sim/zone/zone.h"

namespace plugtherm {
namespace {

struct Athens {
  sim::building::BuildingSpec building;
  sim::weather::WeatherSeries weather;
};

const Athens& Scenario() {
  static const Athens a = [] {
    auto b = sim::building::LoadBuildingSpec(PLUGTHERM_BENCH_DATA_DIR "/buildings/athens_office.toml");
    auto w = sim::weather::ReadEpw(PLUGTHERM_BENCH_DATA_DIR "/weather/GRC_Athens.167160_IWEC.epw");
    if (!b.ok() || !w.ok()) std::abort();
    return Athens{*b, sim::weather::WeatherSeries(std::move(w).value())};
  }();
  return a;
}

void BM_YearOfRbcSteps(benchmark::State& state) {
  const Athens& a = Scenario();
  for (auto _ : state) {
    // Drivers (weather, sun, gains) are part of the cost: they are built for every run.
    const sim::zone::Drivers d = sim::zone::BuildDrivers(a.building, a.weather, 0, 52560, 600);
    sim::zone::Zone z(a.building, 21.0);
    double energy = 0;
    for (const auto& step : d.steps) {
      const int hour = static_cast<int>((step.seconds_of_year % 86400) / 3600);
      const bool occupied = hour >= 6 && hour < 21;
      energy += z.Step(step, 600, occupied ? sim::zone::HvacCommand::Setpoint(22) : sim::zone::HvacCommand::Off(), occupied ? 2 : 0)
                    .electricity_kwh;
    }
    benchmark::DoNotOptimize(energy);
  }
  state.counters["steps_per_s"] = benchmark::Counter(52560, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_YearOfRbcSteps)->Unit(benchmark::kMillisecond);

void RunSeason(benchmark::State& state, const char* controller) {
  const Athens& a = Scenario();
  for (auto _ : state) {
    sim::experiment::RunOptions o;
    o.building = &a.building;
    o.weather = &a.weather;
    o.season = sim::experiment::Season::kWinter;
    o.controller = *sim::controllers::ParseControllerSpec(controller);
    o.config = control::PresetConfig(o.controller.variant);
    o.config.tradeoff = 0.5;
    auto r = sim::experiment::RunSeason(o);
    benchmark::DoNotOptimize(r);
  }
}
void BM_SeasonNfq(benchmark::State& state) { RunSeason(state, "nfq"); }
void BM_SeasonNfqPaper(benchmark::State& state) { RunSeason(state, "nfq-paper"); }
void BM_SeasonOracle(benchmark::State& state) { RunSeason(state, "oracle"); }
BENCHMARK(BM_SeasonNfq)->Unit(benchmark::kSecond)->Iterations(1);

// The process's peak resident set (VmHWM), in MB; ResetPeakRss starts it again from the current
// resident set, so each run's peak is its own.
double PeakRssMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}
void ResetPeakRss() { std::ofstream("/proc/self/clear_refs") << "5"; }

void BM_SeasonZones(benchmark::State& state) {
  const Athens& a = Scenario();
  const int zones = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double peak_mb = 0;
  for (auto _ : state) {
    ResetPeakRss();
    sim::experiment::RunOptions o;
    o.building = &a.building;
    o.weather = &a.weather;
    o.season = sim::experiment::Season::kWinter;
    o.zones = zones;
    o.threads = threads;
    o.controller = *sim::controllers::ParseControllerSpec("nfq");
    o.config = control::PresetConfig(o.controller.variant);
    o.config.tradeoff = 0.5;
    auto r = sim::experiment::RunSeason(o);
    if (!r.ok()) {
      state.SkipWithError(r.status().ToString().c_str());
      return;
    }
    peak_mb = PeakRssMb();
    state.counters["zone_steps_per_s"] = static_cast<double>(r->zone_steps) / r->stepping_seconds;
  }
  state.counters["threads"] = threads;
  state.counters["peak_rss_mb"] = peak_mb;
  state.counters["rss_mb_per_zone"] = peak_mb / zones;
}
BENCHMARK(BM_SeasonZones)->Arg(1)->Arg(100)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_SeasonNfqPaper)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SeasonOracle)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace plugtherm
