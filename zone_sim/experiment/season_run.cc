#include "zone_sim/experiment/season_run.h"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "core/util/random.h"
#include "zone_sim/zone/drivers.h"
#include "zone_sim/zone/zone.h"

namespace plugtherm::experiment {
namespace {

constexpr int kStepSeconds = 600;
constexpr int kWarmupDays = 7;
const LocalSeconds kYearStart = FromCivil(2021, 1, 1);  // any non-leap year: the EPW has 365 days

// People present per step: a seeded draw per hour in [min, max] during occupied hours.
std::vector<int> DrawPeople(const building::BuildingSpec& b, const zone::Drivers& d, uint64_t seed) {
  Random rng(seed);
  std::vector<int> people(d.steps.size(), 0);
  int current = 0;
  for (size_t i = 0; i < d.steps.size(); ++i) {
    const int64_t t = d.steps[i].seconds_of_year;
    const int hour = static_cast<int>((t % 86400) / 3600);
    if (t % 3600 == 0) {
      const int span = b.occupancy.max_people - b.occupancy.min_people + 1;
      current = b.occupancy.min_people + static_cast<int>(rng.Below(static_cast<uint32_t>(span)));
    }
    const bool occupied = hour >= b.occupancy.from_hour && hour < b.occupancy.until_hour;
    people[i] = b.occupied_schedule && occupied ? current : 0;
  }
  return people;
}

struct ZoneRun {
  zone::Zone zone;
  std::unique_ptr<controllers::ZoneController> controller;
  std::vector<int> people;
  double last_energy = 0;
  Kpis kpis;
  double abs_pmv_sum = 0;
  int64_t over_05 = 0, over_075 = 0;
};

void AccumulateComfort(ZoneRun& z, const zone::ZoneStepResult& r, const building::BuildingSpec& b,
                       const control::ComfortAssumptions& comfort, int month, bool summer) {
  auto pmv = comfort.Pmv(r.air_c, r.relative_humidity_pct, r.mean_radiant_c, month);
  const double a = pmv.ok() ? std::fabs(*pmv) : 3.0;
  z.abs_pmv_sum += a;
  z.over_05 += a > 0.5;
  z.over_075 += a > 0.75;
  ++z.kpis.occupied_steps;
  const double lo = summer ? b.comfort_summer_low_c : b.comfort_winter_low_c;
  const double hi = summer ? b.comfort_summer_high_c : b.comfort_winter_high_c;
  const double deviation = r.operative_c < lo ? lo - r.operative_c : r.operative_c > hi ? r.operative_c - hi : 0.0;
  z.kpis.discomfort_kh += deviation * kStepSeconds / 3600.0;
}

void Finish(ZoneRun& z, const building::BuildingSpec& b) {
  Kpis& k = z.kpis;
  const double n = static_cast<double>(std::max<int64_t>(k.occupied_steps, 1));
  k.mean_abs_pmv = z.abs_pmv_sum / n;
  k.frac_abs_pmv_gt_0_5 = static_cast<double>(z.over_05) / n;
  k.frac_abs_pmv_gt_0_75 = static_cast<double>(z.over_075) / n;
  k.energy_kwh_m2 = k.energy_kwh / b.floor_area_m2;
  const controllers::ControllerStats s = z.controller->stats();
  k.retrains = s.retrains;
  k.terminal_events = s.terminal_events;
  k.msatd = s.msatd;
}

Kpis Total(const std::vector<ZoneRun>& zones, const building::BuildingSpec& b) {
  Kpis t;
  double pmv = 0, o5 = 0, o75 = 0, msatd = 0;
  for (const ZoneRun& z : zones) {
    t.energy_kwh += z.kpis.energy_kwh;
    t.discomfort_kh += z.kpis.discomfort_kh;
    t.occupied_steps += z.kpis.occupied_steps;
    t.retrains += z.kpis.retrains;
    t.terminal_events += z.kpis.terminal_events;
    pmv += z.abs_pmv_sum;
    o5 += static_cast<double>(z.over_05);
    o75 += static_cast<double>(z.over_075);
    msatd += z.kpis.msatd / static_cast<double>(zones.size());
  }
  const double n = static_cast<double>(std::max<int64_t>(t.occupied_steps, 1));
  t.mean_abs_pmv = pmv / n;
  t.frac_abs_pmv_gt_0_5 = o5 / n;
  t.frac_abs_pmv_gt_0_75 = o75 / n;
  t.energy_kwh_m2 = t.energy_kwh / (b.floor_area_m2 * static_cast<double>(zones.size()));
  t.msatd = msatd;
  return t;
}

}  // namespace

Result<Season> ParseSeason(const std::string& text) {
  if (text == "winter") return Season::kWinter;
  if (text == "summer") return Season::kSummer;
  return Status::InvalidArgument(fmt::format("unknown season '{}' (winter or summer)", text));
}
const char* ToString(Season s) { return s == Season::kWinter ? "winter" : "summer"; }
int64_t SeasonStartSecond(Season s) { return s == Season::kWinter ? 0 : 151LL * 86400; }
int SeasonDays(Season s) { return s == Season::kWinter ? 90 : 92; }

Result<std::vector<ZoneSetup>> PlanZones(const RunOptions& o) {
  if (o.building == nullptr || o.weather == nullptr) return Status::InvalidArgument("run: building and weather are required");
  if (o.zones < 1 || o.zones > 1024) return Status::InvalidArgument(fmt::format("run: --zones {} outside 1..1024", o.zones));
  const building::BuildingSpec& b = *o.building;
  control::ControllerConfig config = o.config;
  if (b.occupied_schedule) {
    config.occupied_from_hour = b.occupancy.from_hour;
    config.occupied_until_hour = b.occupancy.until_hour;
  }
  // Every controller's settings pass the controller's rule, the rule-based ones too (their
  // tradeoff is reported), and the controller's period is the simulator's step.
  if (Status s = control::ValidateControllerConfig(config); !s.ok()) return Status::InvalidArgument("run: " + s.message());
  if (config.period_s != kStepSeconds)
    return Status::InvalidArgument(
        fmt::format("run: period_s = {} but the simulator steps {} s (set period_s = {})", config.period_s, kStepSeconds, kStepSeconds));
  std::vector<ZoneSetup> zones;
  for (int i = 0; i < o.zones; ++i) {
    control::ControllerConfig zc = config;
    zc.seed = o.seed + static_cast<uint64_t>(i) * 7919;
    zones.push_back({fmt::format("zone{}", i), zc});
  }
  return zones;
}

namespace {

// Controllers in this process; NFQ books as files under book_dir, or in memory.
class InProcessHost final : public ControllerHost {
 public:
  explicit InProcessHost(const RunOptions& o) : o_(o) {}
  Result<std::unique_ptr<controllers::ZoneController>> Make(const ZoneSetup& z) override {
    const std::string book = o_.book_dir.empty() ? ":memory:" : fmt::format("{}/{}.book.sqlite", o_.book_dir, z.zone_id);
    return controllers::MakeController(o_.controller, z.config, z.zone_id, book);
  }
  Status status() const override { return Status::Ok(); }
  Status Finish() override { return Status::Ok(); }

 private:
  const RunOptions& o_;
};

}  // namespace

Result<RunResult> RunSeason(const RunOptions& o, ControllerHost* host) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto planned = PlanZones(o);
  if (!planned.ok()) return planned.status();
  const std::vector<ZoneSetup>& setups = *planned;
  InProcessHost in_process(o);
  if (host == nullptr) host = &in_process;
  const int season_days = SeasonDays(o.season);
  const int days = o.days > 0 ? std::min(o.days, season_days) : season_days;
  const building::BuildingSpec& b = *o.building;
  const control::ControllerConfig& config = setups.front().config;
  const int64_t steps_per_day = 86400 / kStepSeconds;
  const int64_t warmup_steps = kWarmupDays * steps_per_day;
  const int64_t start = SeasonStartSecond(o.season) - warmup_steps * kStepSeconds + weather::kSecondsPerYear;
  const zone::Drivers drivers = zone::BuildDrivers(b, *o.weather, start, warmup_steps + days * steps_per_day, kStepSeconds);

  std::vector<ZoneRun> zones;
  zones.reserve(static_cast<size_t>(o.zones));
  for (const ZoneSetup& setup : setups) {
    auto controller = host->Make(setup);
    if (!controller.ok()) return controller.status();
    zone::Zone zone(b, 21.0);
    if (b.hvac.seasonal) zone.set_mode(o.season == Season::kWinter ? zone::HvacMode::kHeatingOnly : zone::HvacMode::kCoolingOnly);
    zones.push_back(ZoneRun{zone, std::move(controller).value(), DrawPeople(b, drivers, setup.config.seed ^ 0x9e3779b9ULL), 0.0, Kpis{}, 0.0, 0, 0});
  }

  RunResult result;
  result.seed = o.seed;
  const bool summer = o.season == Season::kSummer;
  const double shared_ua = b.shared_wall_area_m2 * b.shared_wall_u_w_m2k;
  double day_td2 = 0;
  int64_t day_td_n = 0;
  std::vector<double> previous_air(zones.size());
  auto stepping_start = std::chrono::steady_clock::now();
  for (size_t s = 0; s < drivers.steps.size(); ++s) {
    const zone::DriverStep& d = drivers.steps[s];
    const bool warmup = static_cast<int64_t>(s) < warmup_steps;
    const LocalSeconds now = kYearStart + d.seconds_of_year;
    const CivilTime civil = ToCivil(now);
    const bool occupied = config.IsOccupiedHour(civil.hour);
    for (size_t i = 0; i < zones.size(); ++i) previous_air[i] = zones[i].zone.air_c();
    if (!warmup) {
      if (static_cast<int64_t>(s) == warmup_steps) stepping_start = std::chrono::steady_clock::now();
      result.zone_steps += static_cast<int64_t>(zones.size());
      for (size_t i = 0; i < zones.size(); ++i) {
        ZoneRun& z = zones[i];
        controllers::StepContext ctx;
        ctx.step = static_cast<int64_t>(s);
        ctx.now = now;
        ctx.occupied = occupied;
        const double radiant = config.radiant_sensor ? z.zone.mean_radiant_c() : std::numeric_limits<double>::quiet_NaN();
        ctx.observation = {d.outdoor_c, d.ghi_w_m2, z.zone.relative_humidity_pct(), z.zone.air_c(), radiant, z.last_energy};
        ctx.zone = &z.zone;
        ctx.drivers = &drivers;
        ctx.people = &z.people;
        z.controller->Submit(ctx);
      }
    }
    for (size_t i = 0; i < zones.size(); ++i) {
      ZoneRun& z = zones[i];
      double coupling = 0;
      if (i > 0) coupling += shared_ua * (previous_air[i - 1] - previous_air[i]);
      if (i + 1 < zones.size()) coupling += shared_ua * (previous_air[i + 1] - previous_air[i]);
      controllers::ControllerCommand cmd;
      if (warmup) {
        cmd.hvac = occupied ? zone::HvacCommand::Deadband(20, 26) : zone::HvacCommand::Off();
      } else {
        cmd = z.controller->Collect();
        if (Status st = host->status(); !st.ok()) return st;
      }
      const zone::ZoneStepResult r = z.zone.Step(d, kStepSeconds, cmd.hvac, z.people[s], coupling);
      z.last_energy = r.electricity_kwh;
      if (warmup) continue;
      z.kpis.energy_kwh += r.electricity_kwh;
      if (occupied) AccumulateComfort(z, r, b, config.comfort, civil.month, summer);
      if (i == 0) {
        if (std::isfinite(cmd.td_error)) { day_td2 += cmd.td_error * cmd.td_error; ++day_td_n; }
        if (o.record_trajectory) {
          auto pmv = config.comfort.Pmv(r.air_c, r.relative_humidity_pct, r.mean_radiant_c, civil.month);
          result.trajectory.push_back({now, d.outdoor_c, d.ghi_w_m2, r.air_c, r.mean_radiant_c, r.relative_humidity_pct,
                                       pmv.ok() ? *pmv : NAN, cmd.setpoint_c, r.electricity_kwh, occupied, cmd.source});
        }
      }
    }
    if (!warmup && (static_cast<int64_t>(s) + 1 - warmup_steps) % steps_per_day == 0) {
      const int day = static_cast<int>((static_cast<int64_t>(s) + 1 - warmup_steps) / steps_per_day);
      result.daily_msatd.push_back(day_td_n ? day_td2 / static_cast<double>(day_td_n) : 0.0);
      day_td2 = 0;
      day_td_n = 0;
      if (o.progress) o.progress(day, days);
    }
  }
  result.stepping_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - stepping_start).count();
  if (Status st = host->Finish(); !st.ok()) return st;
  for (ZoneRun& z : zones) {
    Finish(z, b);
    result.per_zone.push_back(z.kpis);
  }
  result.total = Total(zones, b);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace plugtherm::experiment
