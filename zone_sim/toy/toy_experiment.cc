#include "zone_sim/toy/toy_experiment.h"

#include <cmath>

#include "core/control/decision_cycle.h"
#include "core/storage/transitions_book.h"
#include "core/util/clock.h"
#include "zone_sim/experiment/season_loop.h"

namespace plugtherm::sim::toy {
namespace {

const LocalSeconds kStart = FromCivil(2021, 1, 4);

// The toy zone under a fixed set-point or the learning controller, as the season loop steps it.
class ToyRun final : public experiment::SteppedZones {
 public:
  ToyRun(const ToyRunOptions& o, control::DecisionCycle* cycle, ManualClock& clock)
      : o_(o), cfg_(o.controller), cycle_(cycle), clock_(clock), zone_(o.zone, o.weather, 18.0),
        scored_from_(o.score_last_days > 0 ? (o.days - o.score_last_days) * 86400 / cfg_.period_s : 0) {}

  void Decide(size_t, int64_t i) override {
    now_ = kStart + i * cfg_.period_s;
    clock_.Set(now_);
    occupied_ = cfg_.IsOccupied(now_);
    obs_.outdoor_c = o_.weather.OutdoorC(now_);
    obs_.solar_w_m2 = o_.weather.SolarWm2(now_);
    obs_.indoor_c = zone_.indoor_c();
    obs_.indoor_rh_pct = zone_.indoor_rh_pct(occupied_, now_);
    obs_.energy_kwh = last_energy_;
    hvac_on_ = occupied_;
    setpoint_ = o_.fixed_setpoint_c.value_or(0.0);
    if (cycle_ != nullptr) {
      const control::Decision d = cycle_->Step(obs_);
      hvac_on_ = d.hvac_on;
      setpoint_ = d.setpoint_c;
    }
  }

  Status Advance(size_t, int64_t i) override {
    const bool scored = i >= scored_from_;
    if (occupied_ && scored) {
      auto pmv = cfg_.comfort.Pmv(obs_.indoor_c, obs_.indoor_rh_pct, NAN, ToCivil(now_).month);
      const double a = control::AbsPmvOrWorst(pmv);
      abs_pmv_sum_ += a;
      over_ += a > cfg_.comfort_limit;
      ++kpis_.occupied_steps;
    }
    const ToyStepResult r = zone_.Step(now_, cfg_.period_s, hvac_on_, setpoint_, occupied_);
    last_energy_ = r.electricity_kwh;
    if (scored) kpis_.energy_kwh += r.electricity_kwh;
    return Status::Ok();
  }

  ToyKpis Kpis() const {
    ToyKpis k = kpis_;
    k.seed = cfg_.seed;
    const double n = static_cast<double>(k.occupied_steps);
    k.mean_abs_pmv = k.occupied_steps ? abs_pmv_sum_ / n : 0;
    k.frac_abs_pmv_gt_0_75 = k.occupied_steps ? static_cast<double>(over_) / n : 0;
    if (cycle_ != nullptr) {
      k.retrains = cycle_->stats().retrains;
      k.terminal_events = cycle_->stats().terminal_events;
      k.msatd = cycle_->stats().MeanSquaredTd();
      k.final_epsilon = cycle_->epsilon();
    }
    return k;
  }

 private:
  const ToyRunOptions& o_;
  const control::ControllerConfig& cfg_;
  control::DecisionCycle* cycle_;
  ManualClock& clock_;
  ToyZone zone_;
  const int scored_from_;
  // The step being taken, from Decide to Advance.
  LocalSeconds now_ = 0;
  bool occupied_ = false;
  control::Observation obs_;
  bool hvac_on_ = false;
  double setpoint_ = 0;
  // Running totals.
  ToyKpis kpis_;
  double abs_pmv_sum_ = 0, last_energy_ = 0;
  int64_t over_ = 0;
};

}  // namespace

Result<ToyKpis> RunToyExperiment(const ToyRunOptions& o) {
  ManualClock clock(kStart);
  std::unique_ptr<storage::TransitionsBook> book;
  std::unique_ptr<control::DecisionCycle> cycle;
  if (!o.fixed_setpoint_c) {
    auto b = storage::TransitionsBook::Open(o.book_path);
    if (!b.ok()) return Status::InvalidArgument("toy experiment: " + b.status().message());
    book = std::move(b).value();
    auto c = control::DecisionCycle::Create(o.controller, "toy", book.get(), &clock);
    if (!c.ok()) return Status::InvalidArgument("toy experiment: " + c.status().message());
    cycle = std::move(c).value();
  }
  ToyRun run(o, cycle.get(), clock);
  const int steps = o.days * 86400 / o.controller.period_s;
  if (Status s = experiment::RunSteps({1, 0, steps}, run); !s.ok()) return s;
  return run.Kpis();
}

}  // namespace plugtherm::sim::toy
