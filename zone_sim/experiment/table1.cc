#include "zone_sim/experiment/table1.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <mutex>

#include "zone_sim/experiment/parallel.h"

namespace plugtherm::sim::experiment {
namespace {

Table1Run MakeRun(Season s, const std::string& spec, size_t tradeoff_index, std::string label) {
  return {s, *controllers::ParseControllerSpec(spec), tradeoff_index, std::move(label), {}, {}};
}

std::vector<Table1Run> PlanRuns() {
  std::vector<Table1Run> runs;
  for (const char* learning : {"nfq-paper", "nfq", "pmv-rule"})  // the slow learning runs first, so two threads finish together
    for (Season s : kTable1Seasons)
      for (size_t t = 0; t < kTable1TradeoffCount; ++t)
        runs.push_back(MakeRun(s, learning, t, fmt::format("{} tr={}", learning, kTable1Tradeoffs[t])));
  for (Season s : kTable1Seasons) {
    for (size_t t = 0; t < kTable1TradeoffCount; ++t)
      runs.push_back(MakeRun(s, "oracle", t, fmt::format("oracle tr={}", kTable1Tradeoffs[t])));
    for (int c = 20; c <= 27; ++c) {
      const std::string name = fmt::format("rbc:{}", c);
      runs.push_back(MakeRun(s, name, kTable1MidTradeoff, name));
    }
    runs.push_back(MakeRun(s, "schedule", kTable1MidTradeoff, "schedule"));
  }
  return runs;
}

RunOptions SeasonOptions(const Table1Options& o, const Table1Run& j) {
  RunOptions ro;
  ro.building = o.building;
  ro.weather = o.weather;
  ro.tariff = o.tariff;
  ro.season = j.season;
  ro.days = o.days;
  ro.seed = o.seed;
  ro.controller = j.controller;
  const control::ControllerVariant v = j.controller.variant;
  ro.config = v == control::ControllerVariant::kNfqPaper ? o.paper
              : control::IsDerivedFromNfq(v)            ? control::DeriveFromNfq(v, o.nfq)
                                                        : o.nfq;
  ro.config.precondition_hours = 0;  // the paper's protocol: every controller off until 06:00
  ro.config.tradeoff = j.tradeoff();
  ro.config.seed = o.seed;
  ro.record_trajectory = true;
  return ro;
}

void RunAll(const Table1Options& o, std::vector<Table1Run>& runs) {
  size_t done = 0;
  std::mutex report;
  ParallelFor(runs.size(), o.threads, [&](size_t i) {
    Table1Run& j = runs[i];
    auto r = RunSeason(SeasonOptions(o, j));
    if (r.ok()) j.result = std::move(r).value(); else j.status = r.status();
    std::lock_guard<std::mutex> lock(report);
    ++done;
    if (o.progress)
      o.progress(fmt::format("table1: {}/{} {} {} done in {:.1f} s", done, runs.size(), ToString(j.season), j.label,
                             j.result.wall_seconds));
  });
}

Status RunElsewhere(const Table1Options& o, std::vector<Table1Run>& runs) {
  auto results = o.run_jobs(runs.size());
  if (!results.ok()) return results.status();
  if (results->size() != runs.size())
    return Status::Internal(fmt::format("table1: {} results for {} runs", results->size(), runs.size()));
  for (size_t i = 0; i < runs.size(); ++i) {
    // The figures index every run's trajectory by the season's steps: a result of another
    // length (another plan, a truncated task) is refused, not read past its end.
    const int days = o.days > 0 ? std::min(o.days, SeasonDays(runs[i].season)) : SeasonDays(runs[i].season);
    const size_t steps = Table1StepsPerDay(o) * static_cast<size_t>(days);
    if ((*results)[i].trajectory.size() != steps || (*results)[i].daily_msatd.size() != static_cast<size_t>(days))
      return Status::Corruption(fmt::format("table1: the result of run {} ({} {}) holds {} steps and {} days, not {} and {}", i,
                                            ToString(runs[i].season), runs[i].label, (*results)[i].trajectory.size(),
                                            (*results)[i].daily_msatd.size(), steps, days));
    runs[i].result = std::move((*results)[i]);
  }
  return Status::Ok();
}

}  // namespace

Result<std::vector<Table1Run>> RunTable1(const Table1Options& o) {
  std::vector<Table1Run> runs = PlanRuns();
  if (o.run_jobs) {
    if (Status s = RunElsewhere(o, runs); !s.ok()) return s;
  } else {
    RunAll(o, runs);
  }
  for (const Table1Run& j : runs)
    if (!j.status.ok()) return j.status;
  return runs;
}

size_t Table1JobCount() { return PlanRuns().size(); }

Result<RunResult> RunTable1Job(const Table1Options& o, size_t index) {
  const std::vector<Table1Run> runs = PlanRuns();
  if (index >= runs.size())
    return Status::InvalidArgument(fmt::format("table1: run {} is not one of the plan's 0..{}", index, runs.size() - 1));
  return RunSeason(SeasonOptions(o, runs[index]));
}

size_t Table1StepsPerDay(const Table1Options& o) { return static_cast<size_t>(86400 / o.paper.period_s); }

double SeasonView::EnergySavings(const Table1Run* j) const { return 100.0 * (1.0 - j->result.total.energy_kwh / rbc_energy); }

double SeasonView::ComfortSavings(const Table1Run* j) const { return 100.0 * (1.0 - j->result.total.mean_abs_pmv / rbc_pmv); }

double SeasonView::TradeoffGain(const Table1Run* j, double tr) const {
  return tr * EnergySavings(j) + (1.0 - tr) * ComfortSavings(j);
}

SeasonView ViewOf(const std::vector<Table1Run>& runs, Season s) {
  SeasonView v;
  v.nfq.resize(kTable1TradeoffCount);
  v.product.resize(kTable1TradeoffCount);
  v.rule.resize(kTable1TradeoffCount);
  v.oracle.resize(kTable1TradeoffCount);
  for (const Table1Run& j : runs) {
    if (j.season != s) continue;
    const size_t tri = j.tradeoff_index;
    switch (j.controller.kind) {
      case controllers::ControllerSpec::Kind::kFixed: v.rbc.push_back(&j); break;
      case controllers::ControllerSpec::Kind::kSchedule: v.schedule = &j; break;
      case controllers::ControllerSpec::Kind::kNfq:
        (j.controller.variant == control::ControllerVariant::kNfqPaper  ? v.nfq
         : j.controller.variant == control::ControllerVariant::kPmvRule ? v.rule
                                                                         : v.product)[tri] = &j;
        break;
      case controllers::ControllerSpec::Kind::kOracle: v.oracle[tri] = &j; break;
    }
  }
  for (const Table1Run* j : v.rbc) {
    v.rbc_energy += j->result.total.energy_kwh / static_cast<double>(v.rbc.size());
    v.rbc_pmv += j->result.total.mean_abs_pmv / static_cast<double>(v.rbc.size());
  }
  return v;
}

std::vector<std::string> Dominating(const SeasonView& v, const Table1Run* j) {
  std::vector<std::string> out;
  for (const Table1Run* r : v.rbc)
    if (r->result.total.energy_kwh < j->result.total.energy_kwh && r->result.total.mean_abs_pmv < j->result.total.mean_abs_pmv)
      out.push_back(r->label);
  return out;
}

std::vector<const Table1Run*> FixedParetoFront(const SeasonView& v) {
  std::vector<const Table1Run*> front;
  for (const Table1Run* r : v.rbc)
    if (Dominating(v, r).empty()) front.push_back(r);
  std::sort(front.begin(), front.end(), [](const Table1Run* a, const Table1Run* b) {
    return a->result.total.energy_kwh < b->result.total.energy_kwh;
  });
  return front;
}

double Share(double part, double whole) { return std::fabs(whole) > 1e-9 ? 100.0 * part / whole : NAN; }

}  // namespace plugtherm::sim::experiment
