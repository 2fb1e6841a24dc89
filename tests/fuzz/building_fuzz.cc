// Building TOML: any input is loaded or refused by name; a building that loads simulates a day
// (heated to 21 C, then free-floating) with finite temperatures, humidity and electricity.
#include "tests/fuzz/fuzz_util.h"
#include "zone_sim/building/building_spec.h"
#include "zone_sim/weather/epw.h"
#include "zone_sim/zone/drivers.h"
#include "zone_sim/zone/zone.h"

namespace {

const plugtherm::sim::weather::WeatherSeries& Athens() {
  static const plugtherm::sim::weather::WeatherSeries w = [] {
    auto epw = plugtherm::sim::weather::ReadEpw(PLUGTHERM_SOURCE_DATA_DIR "/weather/GRC_Athens.167160_IWEC.epw");
    plugtherm::fuzz::Require(epw.ok(), "the Athens weather loads");
    return plugtherm::sim::weather::WeatherSeries(std::move(epw).value());
  }();
  return w;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plugtherm;
  auto spec = sim::building::LoadBuildingSpec(fuzz::WriteInput(data, size, ".toml"));
  if (!spec.ok()) return 0;
  const int steps = 144;
  const sim::zone::Drivers drivers = sim::zone::BuildDrivers(*spec, Athens(), 180LL * 86400, steps, 600);
  sim::zone::Zone z(*spec, 21.0);
  for (int i = 0; i < steps; ++i) {
    const auto cmd = i < steps / 2 ? sim::zone::HvacCommand::Setpoint(21) : sim::zone::HvacCommand::Off();
    const sim::zone::ZoneStepResult r = z.Step(drivers.steps[static_cast<size_t>(i)], 600, cmd, spec->occupancy.max_people);
    fuzz::RequireFinite(r.air_c, "air temperature");
    fuzz::RequireFinite(r.mean_radiant_c, "mean radiant temperature");
    fuzz::RequireFinite(r.relative_humidity_pct, "relative humidity");
    fuzz::RequireFinite(r.electricity_kwh, "electricity");
  }
  return 0;
}
