#include "zone_sim/experiment/season_run.h"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "core/util/random.h"
#include "core/util/range_check.h"
#include "zone_sim/experiment/mode_check.h"
#include "zone_sim/experiment/season_loop.h"
#include "zone_sim/zone/drivers.h"
#include "zone_sim/zone/zone.h"

namespace plugtherm::sim::experiment {
namespace {

constexpr int kStepSeconds = 600;
constexpr int kWarmupDays = 7;
using zone::kYearStart;

// People present per step: a seeded draw per hour in [min, max] during occupied hours.
std::vector<int> DrawPeople(const building::BuildingSpec& b, const zone::Drivers& d, uint64_t seed) {
  Random rng(seed);
  std::vector<int> people(d.steps.size(), 0);
  int current = 0;
  for (size_t i = 0; i < d.steps.size(); ++i) {
    const int64_t t = d.steps[i].seconds_of_year;
    if (t % 3600 == 0) {
      const int span = b.occupancy.max_people - b.occupancy.min_people + 1;
      current = b.occupancy.min_people + static_cast<int>(rng.Below(static_cast<uint32_t>(span)));
    }
    people[i] = b.occupied_schedule && b.occupancy.week.IsOccupied(kYearStart + t) ? current : 0;
  }
  return people;
}

struct ZoneRun {
  zone::Zone zone;
  std::unique_ptr<controllers::ZoneController> controller;
  std::vector<int> people;
  double last_energy = 0;
  double last_running_s = 0;
  // What the heat pump did in the last step, as a device reports it (Observation::cooling).
  std::optional<bool> last_cooling;
  Kpis kpis;
  double abs_pmv_sum = 0;
  int64_t over_05 = 0, over_075 = 0;
  std::optional<occupants::Occupant> occupant;
  double last_setpoint_c = 0;  // the thermostat's last set-point, what the occupant turns
  // A year with a seasonal heat pump: the thermostat's changeover sets the zone's mode, judged
  // day by day against the need (mode_check.h).
  std::optional<control::Changeover> changeover;
  std::optional<WrongModeDays> mode_days;
};

// A seasonal heat pump in a year runs on the side its thermostat's changeover chose.
void FollowChangeover(ZoneRun& z) {
  z.zone.set_mode(z.changeover->cooling() ? zone::HvacMode::kCoolingOnly : zone::HvacMode::kHeatingOnly);
}

// The warm-up weeks before scoring hold the zone in a wide comfort band, so that every controller
// starts its scored season from the same thermal state, whatever it would have done.
constexpr double kWarmupHeatBelowC = 20;
constexpr double kWarmupCoolAboveC = 26;

void AccumulateComfort(ZoneRun& z, const zone::ZoneStepResult& r, const building::BuildingSpec& b,
                       const control::ComfortAssumptions& comfort, int month, bool summer) {
  auto pmv = comfort.Pmv(r.air_c, r.relative_humidity_pct, r.mean_radiant_c, month);
  const double a = control::AbsPmvOrWorst(pmv);
  if (z.occupant) z.occupant->Feel(pmv.ok() ? *pmv : NAN);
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
  k.changeover = z.changeover.has_value();
  if (z.changeover) k.mode_changes = z.changeover->changes();
  if (z.mode_days) {
    k.wrong_mode_days = z.mode_days->Total();
    k.worst_week_wrong_mode_days = z.mode_days->WorstWeek();
  }
}

Kpis Total(const std::vector<ZoneRun>& zones, const building::BuildingSpec& b) {
  Kpis t;
  double pmv = 0, o5 = 0, o75 = 0, msatd = 0;
  for (const ZoneRun& z : zones) {
    t.energy_kwh += z.kpis.energy_kwh;
    t.cost_eur += z.kpis.cost_eur;
    t.discomfort_kh += z.kpis.discomfort_kh;
    t.occupied_steps += z.kpis.occupied_steps;
    t.retrains += z.kpis.retrains;
    t.terminal_events += z.kpis.terminal_events;
    t.network_decisions += z.kpis.network_decisions;
    t.network_departures += z.kpis.network_departures;
    t.model_decisions += z.kpis.model_decisions;
    t.changeover = z.kpis.changeover;
    t.mode_changes += z.kpis.mode_changes;
    t.wrong_mode_days += z.kpis.wrong_mode_days;
    t.worst_week_wrong_mode_days = std::max(t.worst_week_wrong_mode_days, z.kpis.worst_week_wrong_mode_days);
    t.min_indoor_unoccupied_c = std::fmin(t.min_indoor_unoccupied_c, z.kpis.min_indoor_unoccupied_c);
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

// The season's timeline: a week of warm-up under a plain thermostat, then the scored days.
struct Timeline {
  int days = 0;
  int64_t warmup_steps = 0;
  int64_t steps = 0;  // warm-up included
};

constexpr int64_t kStepsPerDay = 86400 / kStepSeconds;

Timeline SeasonTimeline(const RunOptions& o) {
  const int season_days = SeasonDays(o.season);
  Timeline t;
  t.days = o.days > 0 ? std::min(o.days, season_days) : season_days;
  t.warmup_steps = kWarmupDays * kStepsPerDay;
  t.steps = t.warmup_steps + t.days * kStepsPerDay;
  return t;
}

zone::Drivers SeasonDrivers(const RunOptions& o, const Timeline& t) {
  const int64_t start = SeasonStartSecond(o.season) - t.warmup_steps * kStepSeconds + weather::kSecondsPerYear;
  return zone::BuildDrivers(*o.building, *o.weather, start, t.steps, kStepSeconds);
}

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

Result<std::vector<ZoneRun>> MakeZones(const RunOptions& o, const std::vector<ZoneSetup>& setups, const zone::Drivers& drivers,
                                       ControllerHost& host) {
  const building::BuildingSpec& b = *o.building;
  std::vector<ZoneRun> zones;
  zones.reserve(setups.size());
  for (const ZoneSetup& setup : setups) {
    auto controller = host.Make(setup);
    if (!controller.ok()) return controller.status();
    constexpr double kInitialC = 21.0;
    zone::Zone zone(b, kInitialC);
    if (b.hvac.seasonal && o.season != Season::kYear)
      zone.set_mode(o.season == Season::kWinter ? zone::HvacMode::kHeatingOnly : zone::HvacMode::kCoolingOnly);
    zones.push_back(ZoneRun{zone, std::move(controller).value(), DrawPeople(b, drivers, setup.config.seed ^ 0x9e3779b9ULL), 0.0, 0.0,
                            std::nullopt, Kpis{}, 0.0, 0, 0, std::nullopt, setup.config.bounds.Clamp(kInitialC), std::nullopt,
                            std::nullopt});
    if (o.occupant) zones.back().occupant.emplace(*o.occupant, kYearStart + SeasonStartSecond(o.season));
    if (b.hvac.seasonal && o.season == Season::kYear) {
      ZoneRun& z = zones.back();
      z.changeover.emplace(o.changeover, kInitialC, drivers.steps.front().outdoor_c);
      FollowChangeover(z);
    }
  }
  return zones;
}

// A row of zones side by side, as the season loop steps them. Neighbours exchange heat through
// their shared wall from the air temperatures they had before the step (air_[s % 2] at step s).
class SeasonZones final : public SteppedZones {
 public:
  SeasonZones(const RunOptions& o, const control::ControllerConfig& config, const Timeline& t, const zone::Drivers& d,
              const std::vector<NeededSide>& needed, std::vector<ZoneRun>& zones, ControllerHost& host, RunResult& result)
      : o_(o), config_(config), timeline_(t), drivers_(d), needed_(needed), zones_(zones), host_(host), result_(result),
        shared_ua_(o.building->shared_wall_area_m2 * o.building->shared_wall_u_w_m2k) {
    for (auto& air : air_) air.resize(zones.size());
    for (size_t i = 0; i < zones.size(); ++i) air_[0][i] = zones[i].zone.air_c();
  }

  // Zones that share walls exchange heat every step: they must step in lockstep.
  bool coupled() const { return shared_ua_ > 0 && zones_.size() > 1; }

  void Decide(size_t i, int64_t s) override {
    if (s < timeline_.warmup_steps) return;
    ZoneRun& z = zones_[i];
    const zone::DriverStep& d = drivers_.steps[static_cast<size_t>(s)];
    controllers::StepContext ctx;
    ctx.step = s;
    ctx.now = kYearStart + d.seconds_of_year;
    ctx.occupied = config_.IsOccupied(ctx.now);
    ctx.warm_up = config_.IsWarmUp(ctx.now);
    const double radiant = config_.radiant_sensor ? z.zone.mean_radiant_c() : std::numeric_limits<double>::quiet_NaN();
    // A seasonal unit reports its mode while idle, so that the rule's side follows a changeover.
    const std::optional<bool> cooling = z.changeover && !z.last_cooling ? std::optional<bool>(z.changeover->cooling()) : z.last_cooling;
    ctx.observation = {d.outdoor_c, d.ghi_w_m2, z.zone.relative_humidity_pct(), z.zone.air_c(), radiant, z.last_energy, {}, cooling};
    ctx.device_running_s = z.last_running_s;
    ctx.tariff = o_.tariff;
    ctx.zone = &z.zone;
    ctx.drivers = &drivers_;
    ctx.people = &z.people;
    if (z.occupant && ctx.occupied) {
      auto pmv = config_.comfort.Pmv(z.zone.air_c(), z.zone.relative_humidity_pct(), z.zone.mean_radiant_c(), ToCivil(ctx.now).month);
      ctx.manual_setpoint_c = z.occupant->Judge(ctx.now, pmv.ok() ? *pmv : NAN, z.last_setpoint_c, config_);
    }
    z.controller->Submit(ctx);
  }

  Status Advance(size_t i, int64_t s) override {
    ZoneRun& z = zones_[i];
    const zone::DriverStep& d = drivers_.steps[static_cast<size_t>(s)];
    const LocalSeconds now = kYearStart + d.seconds_of_year;
    const CivilTime civil = ToCivil(now);
    const bool occupied = config_.IsOccupied(now);
    const bool warmup = s < timeline_.warmup_steps;
    controllers::ControllerCommand cmd;
    if (warmup) {
      cmd.hvac = occupied ? zone::HvacCommand::Deadband(kWarmupHeatBelowC, kWarmupCoolAboveC) : zone::HvacCommand::FrostProtected();
    } else {
      cmd = z.controller->Collect();
      if (Status st = host_.status(); !st.ok()) return st;
      if (cmd.hvac.idle()) cmd.hvac = zone::HvacCommand::FrostProtected();
    }
    const zone::ZoneStepResult r = z.zone.Step(d, kStepSeconds, cmd.hvac, z.people[static_cast<size_t>(s)], Coupling(i, s));
    air_[(s + 1) % 2][i] = z.zone.air_c();
    z.last_energy = r.electricity_kwh;
    z.last_running_s = r.running_s;
    z.last_cooling = r.cooling_w > 0 ? std::optional<bool>(true) : r.heating_w > 0 ? std::optional<bool>(false) : std::nullopt;
    const bool cooled = z.zone.mode() == zone::HvacMode::kCoolingOnly;
    if (z.changeover) TurnIfDue(z, s, civil.month, occupied, cmd.hvac, r);
    if (warmup) return Status::Ok();
    z.kpis.energy_kwh += r.electricity_kwh;
    const double cost_eur = r.electricity_kwh * PriceEurKwh(d);
    z.kpis.cost_eur += cost_eur;
    if (std::isfinite(cmd.setpoint_c)) z.last_setpoint_c = cmd.setpoint_c;
    if (occupied) AccumulateComfort(z, r, *o_.building, config_.comfort, civil.month, SummerBand(civil.month));
    if (occupied && z.mode_days) {
      const int64_t day = (s - timeline_.warmup_steps) / kStepsPerDay;
      z.mode_days->Observe(static_cast<int>(day), cooled, needed_[static_cast<size_t>(day)]);
    }
    if (!occupied) z.kpis.min_indoor_unoccupied_c = std::fmin(z.kpis.min_indoor_unoccupied_c, r.air_c);  // fmin skips NaN
    if (occupied && control::IsNetworkSource(cmd.source)) ++z.kpis.network_decisions;
    if (occupied && cmd.source == control::SetpointSource::kNetwork) ++z.kpis.network_departures;
    if (occupied && cmd.source == control::SetpointSource::kModel) ++z.kpis.model_decisions;
    if (i == 0) RecordZone0(s, now, civil, occupied, d, cmd, r, cost_eur);
    return Status::Ok();
  }

 private:
  // The comfort band of the season, or in a year of the summer-clothing months.
  bool SummerBand(int month) const {
    return o_.season == Season::kYear ? config_.comfort.IsSummer(month) : o_.season == Season::kSummer;
  }
  // The thermostat's changeover sees the step as the thermostat measured it, and sets the mode of
  // the next. Its clock counts steps: the warm-up week's dates are the end of the same year.
  void TurnIfDue(ZoneRun& z, int64_t s, int month, bool occupied, const zone::HvacCommand& cmd,
                 const zone::ZoneStepResult& r) const {
    control::ChangeoverReading c;
    c.time = s * kStepSeconds;
    c.indoor_c = r.air_c;
    c.occupied = occupied;
    c.ran_cooling = z.last_cooling;
    c.running_s = r.running_s;
    const double setpoint = z.changeover->cooling() ? cmd.cooling_setpoint_c : cmd.heating_setpoint_c;
    if (std::isfinite(setpoint)) c.setpoint_c = setpoint;
    if (occupied) {
      const double radiant = config_.radiant_sensor ? r.mean_radiant_c : std::numeric_limits<double>::quiet_NaN();
      if (auto pmv = config_.comfort.Pmv(r.air_c, r.relative_humidity_pct, radiant, month); pmv.ok()) c.pmv = *pmv;
    }
    z.changeover->Observe(c);
    FollowChangeover(z);
  }
  double PriceEurKwh(const zone::DriverStep& d) const {
    return o_.tariff != nullptr ? o_.tariff->MeanEurKwh(d.seconds_of_year, kStepSeconds) : tariff::kDefaultFlatEurKwh;
  }
  double Coupling(size_t i, int64_t s) const {
    const std::vector<double>& before = air_[s % 2];
    double coupling = 0;
    if (i > 0) coupling += shared_ua_ * (before[i - 1] - before[i]);
    if (i + 1 < before.size()) coupling += shared_ua_ * (before[i + 1] - before[i]);
    return coupling;
  }

  // Zone 0's trajectory (when recorded) and its mean squared TD error per day.
  void RecordZone0(int64_t s, LocalSeconds now, const CivilTime& civil, bool occupied, const zone::DriverStep& d,
                   const controllers::ControllerCommand& cmd, const zone::ZoneStepResult& r, double cost_eur) {
    if (std::isfinite(cmd.td_error)) {
      day_td2_ += cmd.td_error * cmd.td_error;
      ++day_td_n_;
    }
    if (o_.record_trajectory) {
      auto pmv = config_.comfort.Pmv(r.air_c, r.relative_humidity_pct, r.mean_radiant_c, civil.month);
      result_.trajectory.push_back({now, d.outdoor_c, d.ghi_w_m2, r.air_c, r.mean_radiant_c, r.relative_humidity_pct,
                                    pmv.ok() ? *pmv : NAN, cmd.setpoint_c, r.electricity_kwh, cost_eur, occupied, cmd.source});
    }
    const int64_t done = s + 1 - timeline_.warmup_steps;
    if (done % kStepsPerDay != 0) return;
    result_.daily_msatd.push_back(day_td_n_ ? day_td2_ / static_cast<double>(day_td_n_) : 0.0);
    day_td2_ = 0;
    day_td_n_ = 0;
    if (o_.progress) o_.progress(static_cast<int>(done / kStepsPerDay), timeline_.days);
  }

  const RunOptions& o_;
  const control::ControllerConfig& config_;
  const Timeline& timeline_;
  const zone::Drivers& drivers_;
  const std::vector<NeededSide>& needed_;  // per scored day; empty without a changeover
  std::vector<ZoneRun>& zones_;
  ControllerHost& host_;
  RunResult& result_;
  const double shared_ua_;
  std::vector<double> air_[2];
  double day_td2_ = 0;
  int64_t day_td_n_ = 0;
};

double SecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Result<Season> ParseSeason(const std::string& text) {
  if (text == "winter") return Season::kWinter;
  if (text == "summer") return Season::kSummer;
  if (text == "year") return Season::kYear;
  return Status::InvalidArgument(fmt::format("unknown season '{}' (winter, summer or year)", text));
}
const char* ToString(Season s) { return s == Season::kWinter ? "winter" : s == Season::kSummer ? "summer" : "year"; }
int64_t SeasonStartSecond(Season s) { return s == Season::kSummer ? 151LL * 86400 : 0; }
int SeasonDays(Season s) { return s == Season::kWinter ? 90 : s == Season::kSummer ? 92 : 365; }

Result<std::vector<ZoneSetup>> PlanZones(const RunOptions& o) {
  if (o.building == nullptr || o.weather == nullptr) return Status::InvalidArgument("run: building and weather are required");
  const Status counts = CheckWholeRanges(
      {{"zones", static_cast<double>(o.zones), 1, 1024}, {"threads", static_cast<double>(o.threads), 1, 256}}, "run");
  if (!counts.ok()) return counts;
  const building::BuildingSpec& b = *o.building;
  control::ControllerConfig config = o.config;
  if (b.occupied_schedule) config.occupancy = b.occupancy.week;
  // Every controller's settings pass the controller's rule, the rule-based ones too (their
  // tradeoff is reported), and the controller's period is the simulator's step.
  if (Status s = control::ValidateControllerConfig(config); !s.ok()) return Status::InvalidArgument("run: " + s.message());
  if (Status s = control::ValidateChangeoverOptions(o.changeover); !s.ok()) return Status::InvalidArgument("run: " + s.message());
  if (o.occupant) {
    if (o.controller.kind != controllers::ControllerSpec::Kind::kNfq)
      return Status::InvalidArgument("run: an occupant changes the set-point through a learning controller's manual path "
                                     "(nfq, nfq-paper, pmv-rule or nfq-network), not " + o.controller.text);
    if (Status s = CheckRanges({{"occupant_preference", o.occupant->preference, -1.5, 1.5}}, "run"); !s.ok()) return s;
  }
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

Result<RunResult> RunSeason(const RunOptions& o, ControllerHost* host) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto setups = PlanZones(o);
  if (!setups.ok()) return setups.status();
  InProcessHost in_process(o);
  if (host == nullptr) host = &in_process;
  const Timeline timeline = SeasonTimeline(o);
  const zone::Drivers drivers = SeasonDrivers(o, timeline);
  auto made = MakeZones(o, *setups, drivers, *host);
  if (!made.ok()) return made.status();
  std::vector<ZoneRun> zones = std::move(made).value();
  std::vector<NeededSide> needed;
  if (zones.front().changeover) {
    needed = NeededSides(*o.building, setups->front().config, drivers, zones.front().people, timeline.warmup_steps, timeline.days,
                         kStepsPerDay);
    for (ZoneRun& z : zones) z.mode_days.emplace(timeline.days);
  }

  RunResult result;
  result.seed = o.seed;
  SeasonZones stepped(o, setups->front().config, timeline, drivers, needed, zones, *host, result);
  const size_t n = zones.size();
  result.threads = static_cast<int>(std::min<int64_t>(o.threads, static_cast<int64_t>(n)));
  const bool lockstep = stepped.coupled();
  if (Status s = RunSteps({n, 0, timeline.warmup_steps, result.threads, lockstep}, stepped); !s.ok()) return s;
  const auto stepping_start = std::chrono::steady_clock::now();
  if (Status s = RunSteps({n, timeline.warmup_steps, timeline.steps, result.threads, lockstep}, stepped); !s.ok()) return s;
  result.stepping_seconds = SecondsSince(stepping_start);
  result.zone_steps = static_cast<int64_t>(n) * (timeline.steps - timeline.warmup_steps);
  if (Status s = host->Finish(); !s.ok()) return s;
  for (ZoneRun& z : zones) {
    Finish(z, *o.building);
    result.per_zone.push_back(z.kpis);
    if (!z.occupant) continue;
    result.occupants.push_back(z.occupant->Report((timeline.days + 6) / 7));
    result.learnt_preference.push_back(z.controller->stats().preference);
  }
  result.total = Total(zones, *o.building);
  result.wall_seconds = SecondsSince(wall_start);
  return result;
}

}  // namespace plugtherm::sim::experiment
