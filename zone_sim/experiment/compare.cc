#include "zone_sim/experiment/compare.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <mutex>
#include <optional>

#include "zone_sim/experiment/parallel.h"

namespace plugtherm::sim::experiment {
namespace {

constexpr double kFixedFrom = 20, kFixedTo = 27;

// One season run. Fixed set-points and the schedule do not depend on the trade-off: run once
// per season and seed (tradeoff_index -1) and scored at every trade-off.
struct Job {
  Season season;
  size_t seed_index;
  int tradeoff_index;  // into CompareOptions::tradeoffs, or -1
  std::string controller;
  int warm_up_hours = -1;  // a baseline's start time; -1: the controller's config's
  RunSummary result;
  Status status;
};

bool IsBaseline(const std::string& controller) { return controller == "schedule" || controller.rfind("rbc:", 0) == 0; }

// The start times every baseline runs at; the last is nfq's own hours (the normalisers').
std::vector<int> StartTimes(const CompareOptions& o) {
  std::vector<int> hours;
  for (int h = o.best_start_times ? 0 : o.nfq.precondition_hours; h <= o.nfq.precondition_hours; ++h) hours.push_back(h);
  return hours;
}

std::vector<Job> PlanJobs(const CompareOptions& o) {
  std::vector<Job> jobs;
  std::vector<std::string> slow = o.learning;  // the slow runs first
  slow.emplace_back("oracle");
  for (const std::string& c : slow)
    for (Season s : o.seasons)
      for (size_t k = 0; k < o.seeds.size(); ++k)
        for (size_t t = 0; t < o.tradeoffs.size(); ++t) jobs.push_back({s, k, static_cast<int>(t), c, -1, {}, {}});
  for (Season s : o.seasons)
    for (size_t k = 0; k < o.seeds.size(); ++k)
      for (int h : StartTimes(o)) {
        jobs.push_back({s, k, -1, "schedule", h, {}, {}});
        for (double c = kFixedFrom; c <= kFixedTo; c += 1) jobs.push_back({s, k, -1, fmt::format("rbc:{:g}", c), h, {}, {}});
      }
  return jobs;
}

Result<RunSummary> RunJob(const CompareOptions& o, const Job& j) {
  auto spec = controllers::ParseControllerSpec(j.controller);
  if (!spec.ok()) return spec.status();
  RunOptions r;
  r.building = o.building;
  r.weather = o.weather;
  r.tariff = o.tariff;
  r.season = j.season;
  r.days = o.days;
  r.seed = o.seeds[j.seed_index];
  r.controller = *spec;
  r.config = o.ConfigFor(j.controller);
  r.config.tradeoff = j.tradeoff_index >= 0 ? o.tradeoffs[static_cast<size_t>(j.tradeoff_index)] : 0.5;
  r.config.seed = r.seed;
  if (j.warm_up_hours >= 0) r.config.precondition_hours = j.warm_up_hours;
  r.record_trajectory = true;
  auto result = RunSeason(r);
  if (!result.ok()) return result.status();
  return Summarise(*result, o.first_days);
}

Spread MakeSpread(std::vector<double> values) {
  Spread s;
  s.values = std::move(values);
  if (s.values.empty()) return s;
  double sum = 0;
  for (double v : s.values) sum += v;
  s.mean = sum / static_cast<double>(s.values.size());
  s.min = *std::min_element(s.values.begin(), s.values.end());
  s.max = *std::max_element(s.values.begin(), s.values.end());
  return s;
}

// The runs of one season, looked up by controller, seed, trade-off and (a baseline's) start
// time: -1 is nfq's hours.
class SeasonRuns {
 public:
  SeasonRuns(const std::vector<Job>& jobs, Season s, int nfq_hours) : nfq_hours_(nfq_hours) {
    for (const Job& j : jobs)
      if (j.season == s) runs_.push_back(&j);
  }
  const RunSummary& Get(const std::string& controller, size_t seed, int tradeoff, int hours = -1) const {
    const int want = hours >= 0 ? hours : nfq_hours_;
    for (const Job* j : runs_)
      if (j->controller == controller && j->seed_index == seed && (j->tradeoff_index == tradeoff || j->tradeoff_index < 0) &&
          (j->warm_up_hours < 0 || j->warm_up_hours == want))
        return j->result;
    return empty_;
  }

 private:
  std::vector<const Job*> runs_;
  int nfq_hours_;
  RunSummary empty_;
};

struct SeedNorms {
  Normaliser season, first_days;
};

SeedNorms NormsOf(const SeasonRuns& runs, size_t seed, bool billed) {
  SeedNorms n{{0, 0}, {0, 0}};
  int count = 0;
  for (double c = kFixedFrom; c <= kFixedTo; c += 1, ++count) {
    const RunSummary& r = runs.Get(fmt::format("rbc:{:g}", c), seed, -1);
    n.season.energy_kwh += EnergyTerm(r.total.energy_kwh, r.total.cost_eur, billed);
    n.season.abs_pmv += r.total.mean_abs_pmv;
    const Window& w = r.first_days;
    n.first_days.energy_kwh += EnergyTerm(w.energy_kwh, w.cost_eur, billed);
    n.first_days.abs_pmv += w.mean_abs_pmv;
  }
  for (Normaliser* x : {&n.season, &n.first_days}) {
    x->energy_kwh /= count;
    x->abs_pmv /= count;
  }
  return n;
}

ControllerRow MakeRow(const CompareOptions& o, const SeasonRuns& runs, const std::vector<SeedNorms>& norms,
                      const std::string& controller, int t, int hours = -1) {
  const double tr = o.tradeoffs[static_cast<size_t>(t)];
  const bool billed = o.tariff != nullptr;
  std::vector<double> j, fj, e, cost, p, over, changes, reversals, retrains, learnt, network, wrong, worst;
  bool changeover = false;
  for (size_t k = 0; k < o.seeds.size(); ++k) {
    const RunSummary& r = runs.Get(controller, k, t, hours);
    j.push_back(Objective(tr, EnergyTerm(r.total.energy_kwh, r.total.cost_eur, billed), r.total.mean_abs_pmv, norms[k].season));
    const Window& w = r.first_days;
    fj.push_back(Objective(tr, EnergyTerm(w.energy_kwh, w.cost_eur, billed), w.mean_abs_pmv, norms[k].first_days));
    e.push_back(r.total.energy_kwh);
    cost.push_back(r.total.cost_eur);
    p.push_back(r.total.mean_abs_pmv);
    over.push_back(r.total.frac_abs_pmv_gt_0_75);
    const SetpointMoves& m = r.moves;
    changes.push_back(m.changes_per_day);
    reversals.push_back(m.reversals_per_day);
    retrains.push_back(static_cast<double>(r.total.retrains));
    const double occupied = static_cast<double>(std::max<int64_t>(r.total.occupied_steps, 1));
    network.push_back(static_cast<double>(r.total.network_decisions) / occupied);
    learnt.push_back(static_cast<double>(r.total.network_decisions + r.total.model_decisions) / occupied);
    changeover |= r.total.changeover;
    wrong.push_back(static_cast<double>(r.total.wrong_mode_days));
    worst.push_back(static_cast<double>(r.total.worst_week_wrong_mode_days));
  }
  ControllerRow row;
  row.controller = controller;
  if (IsBaseline(controller)) row.warm_up_hours = hours >= 0 ? hours : o.nfq.precondition_hours;
  row.j = MakeSpread(j);
  row.first_days_j = MakeSpread(fj);
  row.energy_kwh = MakeSpread(e);
  row.cost_eur = MakeSpread(cost);
  row.mean_abs_pmv = MakeSpread(p);
  row.share_over_075 = MakeSpread(over);
  row.changes_per_day = MakeSpread(changes);
  row.reversals_per_day = MakeSpread(reversals);
  row.retrains = MakeSpread(retrains);
  row.learnt_share = MakeSpread(learnt);
  row.network_share = MakeSpread(network);
  row.changeover = changeover;
  if (changeover) {
    row.wrong_mode_days = MakeSpread(wrong);
    row.worst_week_wrong_mode_days = MakeSpread(worst);
  }
  row.admissible = row.share_over_075.mean <= kAdmissibleShareOver075;
  double e_rbc = 0, p_rbc = 0;
  for (const SeedNorms& n : norms) {
    e_rbc += n.season.energy_kwh / static_cast<double>(norms.size());
    p_rbc += n.season.abs_pmv / static_cast<double>(norms.size());
  }
  // Against the same term J uses: the bill's saving when billed.
  row.energy_savings_pct = 100.0 * (1.0 - EnergyTerm(row.energy_kwh.mean, row.cost_eur.mean, billed) / e_rbc);
  row.comfort_savings_pct = 100.0 * (1.0 - row.mean_abs_pmv.mean / p_rbc);
  return row;
}

// A baseline's row at its best start time in the cell: the lowest J among the admissible ones,
// or among all when none is.
ControllerRow BestStartRow(const CompareOptions& o, const SeasonRuns& runs, const std::vector<SeedNorms>& norms,
                           const std::string& controller, int t) {
  std::optional<ControllerRow> best;
  for (int h : StartTimes(o)) {
    ControllerRow row = MakeRow(o, runs, norms, controller, t, h);
    const bool better = !best || (row.admissible && !best->admissible) ||
                        (row.admissible == best->admissible && row.j.mean < best->j.mean);
    if (better) best = std::move(row);
  }
  return *best;
}

CompareCell MakeCell(const CompareOptions& o, const std::vector<Job>& jobs, Season s, int t) {
  const SeasonRuns runs(jobs, s, o.nfq.precondition_hours);
  std::vector<SeedNorms> norms;
  for (size_t k = 0; k < o.seeds.size(); ++k) norms.push_back(NormsOf(runs, k, o.tariff != nullptr));
  CompareCell cell;
  cell.season = s;
  cell.tradeoff = o.tradeoffs[static_cast<size_t>(t)];
  std::vector<std::string> names;
  for (double c = kFixedFrom; c <= kFixedTo; c += 1) names.push_back(fmt::format("rbc:{:g}", c));
  names.emplace_back("schedule");
  names.emplace_back("oracle");
  for (const std::string& c : o.learning) names.push_back(c);
  for (const std::string& n : names)
    cell.rows.push_back(IsBaseline(n) ? BestStartRow(o, runs, norms, n, t) : MakeRow(o, runs, norms, n, t));
  cell.best_fixed_j = std::numeric_limits<double>::infinity();
  for (const ControllerRow& r : cell.rows) {
    if (r.controller.rfind("rbc:", 0) == 0 && r.admissible && r.j.mean < cell.best_fixed_j) {
      cell.best_fixed_j = r.j.mean;
      cell.best_fixed = r.Label();
    }
  }
  if (cell.best_fixed.empty()) cell.best_fixed_j = NAN;
  cell.schedule_j = cell.Find("schedule")->j.mean;
  cell.oracle_j = cell.Find("oracle")->j.mean;
  for (ControllerRow& r : cell.rows) {
    const double gain = 1.0 - cell.oracle_j;
    r.oracle_share = std::fabs(gain) > 1e-12 ? (1.0 - r.j.mean) / gain : 0.0;
  }
  return cell;
}

}  // namespace

std::string ControllerRow::Label() const {
  return warm_up_hours >= 0 ? fmt::format("{} ({} h)", controller, warm_up_hours) : controller;
}

const ControllerRow* CompareCell::Find(const std::string& controller) const {
  for (const ControllerRow& r : rows)
    if (r.controller == controller) return &r;
  return nullptr;
}

Status CheckCompareOptions(const CompareOptions& o) {
  if (o.building == nullptr || o.weather == nullptr) return Status::InvalidArgument("compare: building and weather are required");
  if (o.seeds.empty() || o.seasons.empty() || o.tradeoffs.empty())
    return Status::InvalidArgument("compare: at least one season, seed and trade-off");
  return Status::Ok();
}

size_t CompareJobCount(const CompareOptions& o) { return PlanJobs(o).size(); }

Result<RunSummary> RunCompareJob(const CompareOptions& o, size_t index) {
  if (Status s = CheckCompareOptions(o); !s.ok()) return s;
  const std::vector<Job> jobs = PlanJobs(o);
  if (index >= jobs.size()) return Status::InvalidArgument(fmt::format("compare: run {} of a plan of {}", index, jobs.size()));
  return RunJob(o, jobs[index]);
}

namespace {

void RunHere(const CompareOptions& o, std::vector<Job>& jobs) {
  std::mutex report;
  size_t done = 0;
  ParallelFor(jobs.size(), o.threads, [&](size_t i) {
    Job& j = jobs[i];
    auto summary = RunJob(o, j);
    j.status = summary.status();
    if (summary.ok()) j.result = *summary;
    std::lock_guard<std::mutex> lock(report);
    ++done;
    if (o.progress) {
      const std::string tr = j.tradeoff_index >= 0 ? fmt::format(" tr={:g}", o.tradeoffs[static_cast<size_t>(j.tradeoff_index)]) : "";
      o.progress(fmt::format("compare: {}/{} {} {}{} seed {} ({:.1f} s)", done, jobs.size(), ToString(j.season), j.controller, tr,
                             o.seeds[j.seed_index], j.result.wall_seconds));
    }
  });
}

Status RunElsewhere(const CompareOptions& o, std::vector<Job>& jobs) {
  auto summaries = o.run_jobs(jobs.size());
  if (!summaries.ok()) return summaries.status();
  if (summaries->size() != jobs.size())
    return Status::Internal(fmt::format("compare: {} results for {} runs", summaries->size(), jobs.size()));
  for (size_t i = 0; i < jobs.size(); ++i) jobs[i].result = (*summaries)[i];
  return Status::Ok();
}

}  // namespace

Result<CompareResult> RunCompare(const CompareOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (Status s = CheckCompareOptions(o); !s.ok()) return s;
  std::vector<Job> jobs = PlanJobs(o);
  if (o.run_jobs) {
    if (Status s = RunElsewhere(o, jobs); !s.ok()) return s;
  } else {
    RunHere(o, jobs);
  }
  for (const Job& j : jobs)
    if (!j.status.ok()) return j.status;
  CompareResult result;
  result.seeds = o.seeds;
  result.tariff = tariff::BillingSource(o.tariff);
  for (Season s : o.seasons)
    for (size_t t = 0; t < o.tradeoffs.size(); ++t) result.cells.push_back(MakeCell(o, jobs, s, static_cast<int>(t)));
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace plugtherm::sim::experiment
