// plugtherm-bench, simulator part:
//   BM_YearOfRbcSteps   one zone, a whole year of 10-minute steps under a fixed set-point
//   BM_SeasonNfq        a 90-day winter on athens_office with the product's learning controller (tr 0.5)
//   BM_SeasonNfqPaper   the same with the paper's controller
//   BM_SeasonOracle     the same season under the MPC oracle
#include <benchmark/benchmark.h>

#include "zone_sim/experiment/season_run.h"
#include "zone_sim/weather/epw.h"
#include "zone_sim/zone/drivers.h"
#include "zone_sim/zone/zone.h"

namespace plugtherm {
namespace {

struct Athens {
  building::BuildingSpec building;
  weather::WeatherSeries weather;
};

const Athens& Scenario() {
  static const Athens a = [] {
    auto b = building::LoadBuildingSpec(PLUGTHERM_BENCH_DATA_DIR "/buildings/athens_office.toml");
    auto w = weather::ReadEpw(PLUGTHERM_BENCH_DATA_DIR "/weather/GRC_Athens.167160_IWEC.epw");
    if (!b.ok() || !w.ok()) std::abort();
    return Athens{*b, weather::WeatherSeries(std::move(w).value())};
  }();
  return a;
}

void BM_YearOfRbcSteps(benchmark::State& state) {
  const Athens& a = Scenario();
  for (auto _ : state) {
    // Drivers (weather, sun, gains) are part of the cost: they are built for every run.
    const zone::Drivers d = zone::BuildDrivers(a.building, a.weather, 0, 52560, 600);
    zone::Zone z(a.building, 21.0);
    double energy = 0;
    for (const auto& step : d.steps) {
      const int hour = static_cast<int>((step.seconds_of_year % 86400) / 3600);
      const bool occupied = hour >= 6 && hour < 21;
      energy += z.Step(step, 600, occupied ? zone::HvacCommand::Setpoint(22) : zone::HvacCommand::Off(), occupied ? 2 : 0)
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
    experiment::RunOptions o;
    o.building = &a.building;
    o.weather = &a.weather;
    o.season = experiment::Season::kWinter;
    o.controller = *controllers::ParseControllerSpec(controller);
    o.config = control::PresetConfig(o.controller.variant);
    o.config.tradeoff = 0.5;
    auto r = experiment::RunSeason(o);
    benchmark::DoNotOptimize(r);
  }
}
void BM_SeasonNfq(benchmark::State& state) { RunSeason(state, "nfq"); }
void BM_SeasonNfqPaper(benchmark::State& state) { RunSeason(state, "nfq-paper"); }
void BM_SeasonOracle(benchmark::State& state) { RunSeason(state, "oracle"); }
BENCHMARK(BM_SeasonNfq)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SeasonNfqPaper)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SeasonOracle)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace plugtherm
