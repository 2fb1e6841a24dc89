#include "zone_sim/experiment/table1.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <iterator>
#include <mutex>
#include <thread>

#include "zone_sim/experiment/report.h"
#include "zone_sim/experiment/season_run.h"

namespace plugtherm::sim::experiment {
namespace {

constexpr double kTradeoffs[] = {0.0, 0.5, 1.0};
constexpr size_t kTradeoffCount = std::size(kTradeoffs);
constexpr size_t kMidTradeoff = 1;  // kTradeoffs[1] = 0.5, what the baselines run at
constexpr Season kSeasons[] = {Season::kWinter, Season::kSummer};

// Trajectory points per day: RunSeason steps at the controllers' period (it refuses another).
size_t StepsPerDay(const Table1Options& o) { return static_cast<size_t>(86400 / o.paper.period_s); }

// Paper Table 1, (winter, summer) per trade-off 0, 0.5, 1.
struct PaperRow { double retrains[2], msatd[2], energy_pct[2], comfort_pct[2]; };
constexpr PaperRow kPaper[] = {
    {{180, 112}, {0.0135, 0.0068}, {-7.8, 10.8}, {11.9, 41.8}},
    {{207, 157}, {0.0198, 0.0159}, {28.4, 32.4}, {-3.9, 27.4}},
    {{303, 223}, {0.0284, 0.0322}, {59.2, 48.3}, {-23.3, 5.8}},
};

struct Job {
  Season season;
  controllers::ControllerSpec controller;
  size_t tradeoff_index = kMidTradeoff;  // into kTradeoffs
  double tradeoff() const { return kTradeoffs[tradeoff_index]; }
  std::string label;
  RunResult result;
  Status status;
};

std::vector<Job> PlanJobs() {
  std::vector<Job> jobs;
  for (const char* learning : {"nfq-paper", "nfq"})  // the slow learning runs first, so two threads finish together
    for (Season s : kSeasons)
      for (size_t t = 0; t < kTradeoffCount; ++t)
        jobs.push_back({s, *controllers::ParseControllerSpec(learning), t, fmt::format("{} tr={}", learning, kTradeoffs[t]), {}, {}});
  for (Season s : kSeasons) {
    for (size_t t = 0; t < kTradeoffCount; ++t)
      jobs.push_back({s, *controllers::ParseControllerSpec("oracle"), t, fmt::format("oracle tr={}", kTradeoffs[t]), {}, {}});
    for (int c = 20; c <= 27; ++c) {
      const std::string name = fmt::format("rbc:{}", c);
      jobs.push_back({s, *controllers::ParseControllerSpec(name), kMidTradeoff, name, {}, {}});
    }
    jobs.push_back({s, *controllers::ParseControllerSpec("schedule"), kMidTradeoff, "schedule", {}, {}});
  }
  return jobs;
}

void RunJobs(const Table1Options& o, std::vector<Job>& jobs) {
  std::atomic<size_t> next{0}, done{0};
  std::mutex report;
  auto worker = [&] {
    for (size_t i; (i = next++) < jobs.size();) {
      Job& j = jobs[i];
      RunOptions ro;
      ro.building = o.building;
      ro.weather = o.weather;
      ro.season = j.season;
      ro.days = o.days;
      ro.seed = o.seed;
      ro.controller = j.controller;
      ro.config = j.controller.variant == control::ControllerVariant::kNfqPaper ? o.paper : o.nfq;
      ro.config.tradeoff = j.tradeoff();
      ro.config.seed = o.seed;
      ro.record_trajectory = true;
      auto r = RunSeason(ro);
      if (r.ok()) j.result = std::move(r).value(); else j.status = r.status();
      std::lock_guard<std::mutex> lock(report);
      if (o.progress)
        o.progress(fmt::format("table1: {}/{} {} {} done in {:.1f} s", ++done, jobs.size(), ToString(j.season), j.label,
                               j.result.wall_seconds));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, o.threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

struct SeasonView {
  // nfq: the paper's controller (nfq-paper); product: nfq. Learning runs and the oracle are
  // indexed like kTradeoffs.
  std::vector<const Job*> rbc, nfq, product, oracle;
  const Job* schedule = nullptr;
  double rbc_energy = 0, rbc_pmv = 0;
  double EnergySavings(const Job* j) const { return 100.0 * (1.0 - j->result.total.energy_kwh / rbc_energy); }
  double ComfortSavings(const Job* j) const { return 100.0 * (1.0 - j->result.total.mean_abs_pmv / rbc_pmv); }
  // Savings in the trade-off's own terms: 1 - (tr E / E_rbc + (1 - tr) |PMV| / |PMV|_rbc).
  double TradeoffGain(const Job* j, double tr) const { return tr * EnergySavings(j) + (1.0 - tr) * ComfortSavings(j); }
};

SeasonView ViewOf(const std::vector<Job>& jobs, Season s) {
  SeasonView v;
  v.nfq.resize(kTradeoffCount);
  v.product.resize(kTradeoffCount);
  v.oracle.resize(kTradeoffCount);
  for (const Job& j : jobs) {
    if (j.season != s) continue;
    const size_t tri = j.tradeoff_index;
    switch (j.controller.kind) {
      case controllers::ControllerSpec::Kind::kFixed: v.rbc.push_back(&j); break;
      case controllers::ControllerSpec::Kind::kSchedule: v.schedule = &j; break;
      case controllers::ControllerSpec::Kind::kNfq:
        (j.controller.variant == control::ControllerVariant::kNfqPaper ? v.nfq : v.product)[tri] = &j;
        break;
      case controllers::ControllerSpec::Kind::kOracle: v.oracle[tri] = &j; break;
    }
  }
  for (const Job* j : v.rbc) {
    v.rbc_energy += j->result.total.energy_kwh / static_cast<double>(v.rbc.size());
    v.rbc_pmv += j->result.total.mean_abs_pmv / static_cast<double>(v.rbc.size());
  }
  return v;
}

// RBCs that beat `j` in energy and in comfort at once.
std::vector<std::string> Dominating(const SeasonView& v, const Job* j) {
  std::vector<std::string> out;
  for (const Job* r : v.rbc)
    if (r->result.total.energy_kwh < j->result.total.energy_kwh && r->result.total.mean_abs_pmv < j->result.total.mean_abs_pmv)
      out.push_back(r->label);
  return out;
}

double Share(double part, double whole) { return std::fabs(whole) > 1e-9 ? 100.0 * part / whole : NAN; }

// A learning run at kTradeoffs[t]: its KPIs, savings, dominating RBCs and share of the oracle's gains.
nlohmann::json LearningJson(const SeasonView& v, const Job* run, size_t t) {
  nlohmann::json n = ToJson(run->result.total);
  n["energy_savings_pct"] = v.EnergySavings(run);
  n["comfort_savings_pct"] = v.ComfortSavings(run);
  n["dominated_by"] = Dominating(v, run);
  n["share_of_oracle_energy_savings_pct"] = Share(v.EnergySavings(run), v.EnergySavings(v.oracle[t]));
  n["share_of_oracle_comfort_savings_pct"] = Share(v.ComfortSavings(run), v.ComfortSavings(v.oracle[t]));
  n["tradeoff_gain_pct"] = v.TradeoffGain(run, kTradeoffs[t]);
  n["share_of_oracle_tradeoff_gain_pct"] = Share(v.TradeoffGain(run, kTradeoffs[t]), v.TradeoffGain(v.oracle[t], kTradeoffs[t]));
  return n;
}

nlohmann::json BuildJson(const Table1Options& o, const std::vector<Job>& jobs) {
  nlohmann::json j;
  j["building"] = o.building->name;
  j["weather"] = o.weather->epw().name;
  j["seed"] = o.seed;
  j["days"] = o.days;
  for (Season s : kSeasons) {
    const SeasonView v = ViewOf(jobs, s);
    nlohmann::json sj;
    sj["rbc_mean"] = {{"energy_kwh", v.rbc_energy}, {"mean_abs_pmv", v.rbc_pmv}};
    for (const Job* r : v.rbc) sj["rbc"][r->label] = ToJson(r->result.total);
    sj["schedule"] = ToJson(v.schedule->result.total);
    sj["schedule"]["energy_savings_pct"] = v.EnergySavings(v.schedule);
    sj["schedule"]["comfort_savings_pct"] = v.ComfortSavings(v.schedule);
    for (size_t t = 0; t < kTradeoffCount; ++t) {
      const std::string key = fmt::format("{}", kTradeoffs[t]);
      const int si = s == Season::kWinter ? 0 : 1;
      nlohmann::json n = LearningJson(v, v.nfq[t], t);
      n["paper"] = {{"retrains", kPaper[t].retrains[si]}, {"msatd", kPaper[t].msatd[si]},
                    {"energy_savings_pct", kPaper[t].energy_pct[si]}, {"comfort_savings_pct", kPaper[t].comfort_pct[si]}};
      sj["nfq-paper"][key] = n;
      sj["nfq"][key] = LearningJson(v, v.product[t], t);
      nlohmann::json orc = ToJson(v.oracle[t]->result.total);
      orc["energy_savings_pct"] = v.EnergySavings(v.oracle[t]);
      orc["comfort_savings_pct"] = v.ComfortSavings(v.oracle[t]);
      sj["oracle"][key] = orc;
    }
    j["seasons"][ToString(s)] = sj;
  }
  return j;
}

std::string Pct(double v) { return std::isfinite(v) ? fmt::format("{:+.1f} %", v) : "n/a"; }

std::string BuildMarkdown(const Table1Options& o, const std::vector<Job>& jobs, double wall_s) {
  const SeasonView w = ViewOf(jobs, Season::kWinter), s = ViewOf(jobs, Season::kSummer);
  std::string md = fmt::format("# Table 1 on {} with {}\n\n", o.building->name, std::filesystem::path(o.weather->epw().name).filename().string());
  md += fmt::format("Seed {}; {}; winter 1 Jan - 31 Mar, summer 1 Jun - 31 Aug, 10-minute steps, occupied {:02}:00-{:02}:00. "
                    "Savings are against the mean of the fixed set-points 20..27 C (energy {:.1f} / {:.1f} kWh, mean |PMV| "
                    "{:.3f} / {:.3f} winter / summer). Paper figures are for its Crete office in 2010, so only the pattern "
                    "compares. Made by `plugtherm-sim table1` in {:.0f} s.\n\n",
                    o.seed, o.days > 0 ? fmt::format("first {} days of each season", o.days) : "whole seasons",
                    o.building->occupancy.from_hour, o.building->occupancy.until_hour, w.rbc_energy, s.rbc_energy,
                    w.rbc_pmv, s.rbc_pmv, wall_s);
  md += "## Learning performance\n\n| controller | tradeoff | retrains (w / s) | paper | MSATD (w / s) | paper |\n|---|---|---|---|---|---|\n";
  for (const char* name : {"nfq-paper", "nfq"}) {
    const bool paper = std::string(name) == "nfq-paper";
    const auto& wr = paper ? w.nfq : w.product;
    const auto& sr = paper ? s.nfq : s.product;
    for (size_t t = 0; t < kTradeoffCount; ++t)
      md += fmt::format("| {} | {} | {} / {} | {:.0f} / {:.0f} | {:.4f} / {:.4f} | {:.4f} / {:.4f} |\n", name, kTradeoffs[t],
                        wr[t]->result.total.retrains, sr[t]->result.total.retrains, kPaper[t].retrains[0],
                        kPaper[t].retrains[1], wr[t]->result.total.msatd, sr[t]->result.total.msatd, kPaper[t].msatd[0],
                        kPaper[t].msatd[1]);
  }
  md += "\n## Control performance\n\n| controller | tradeoff | energy savings (w / s) | paper | comfort savings (w / s) | paper | RBCs better in both |\n|---|---|---|---|---|---|---|\n";
  for (const char* name : {"nfq-paper", "nfq"}) {
    const bool paper = std::string(name) == "nfq-paper";
    const auto& wr = paper ? w.nfq : w.product;
    const auto& sr = paper ? s.nfq : s.product;
    for (size_t t = 0; t < kTradeoffCount; ++t) {
      auto dom = Dominating(w, wr[t]);
      auto dom_s = Dominating(s, sr[t]);
      dom.insert(dom.end(), dom_s.begin(), dom_s.end());
      md += fmt::format("| {} | {} | {} / {} | {:+.1f} / {:+.1f} % | {} / {} | {:+.1f} / {:+.1f} % | {} |\n", name, kTradeoffs[t],
                        Pct(w.EnergySavings(wr[t])), Pct(s.EnergySavings(sr[t])), kPaper[t].energy_pct[0],
                        kPaper[t].energy_pct[1], Pct(w.ComfortSavings(wr[t])), Pct(s.ComfortSavings(sr[t])),
                        kPaper[t].comfort_pct[0], kPaper[t].comfort_pct[1], dom.empty() ? "none" : fmt::format("{}", fmt::join(dom, ", ")));
    }
  }
  md += "\n## Against the oracle (MPC that knows the model and the weather, same actions and cost)\n\n"
        "The trade-off gain is tr x energy savings + (1 - tr) x comfort savings, the objective each "
        "controller was given; the share is the learning controller's gain over the oracle's.\n\n"
        "| tradeoff | oracle energy savings (w / s) | oracle comfort savings (w / s) | oracle trade-off gain (w / s) | nfq-paper share (w / s) | nfq share (w / s) |\n|---|---|---|---|---|---|\n";
  for (size_t t = 0; t < kTradeoffCount; ++t) {
    const double tr = kTradeoffs[t];
    md += fmt::format("| {} | {} / {} | {} / {} | {} / {} | {} / {} | {} / {} |\n", tr, Pct(w.EnergySavings(w.oracle[t])),
                      Pct(s.EnergySavings(s.oracle[t])), Pct(w.ComfortSavings(w.oracle[t])), Pct(s.ComfortSavings(s.oracle[t])),
                      Pct(w.TradeoffGain(w.oracle[t], tr)), Pct(s.TradeoffGain(s.oracle[t], tr)),
                      Pct(Share(w.TradeoffGain(w.nfq[t], tr), w.TradeoffGain(w.oracle[t], tr))),
                      Pct(Share(s.TradeoffGain(s.nfq[t], tr), s.TradeoffGain(s.oracle[t], tr))),
                      Pct(Share(w.TradeoffGain(w.product[t], tr), w.TradeoffGain(w.oracle[t], tr))),
                      Pct(Share(s.TradeoffGain(s.product[t], tr), s.TradeoffGain(s.oracle[t], tr))));
  }
  md += "\n## Every controller\n\n| season | controller | energy kWh | kWh/m2 | mean abs PMV | share abs PMV > 0.5 | > 0.75 | discomfort K h | retrains | terminal events |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (Season season : kSeasons) {
    for (const Job& j : jobs) {
      if (j.season != season) continue;
      const Kpis& k = j.result.total;
      md += fmt::format("| {} | {} | {:.1f} | {:.2f} | {:.3f} | {:.3f} | {:.3f} | {:.1f} | {} | {} |\n", ToString(season), j.label,
                        k.energy_kwh, k.energy_kwh_m2, k.mean_abs_pmv, k.frac_abs_pmv_gt_0_5, k.frac_abs_pmv_gt_0_75,
                        k.discomfort_kh, k.retrains, k.terminal_events);
    }
  }
  md += "\n## Figures\n\n![Fig. 3](fig3_day.png)\n\n![Fig. 4](fig4_td.png)\n\n![Fig. 5](fig5_energy_comfort.png)\n";
  return md;
}

// The occupied day, in the last third of summer, whose mean outdoor temperature is closest to
// the season's: a typical day once the controller has learned.
size_t TypicalDayStart(const RunResult& r, size_t per_day) {
  const size_t days = r.trajectory.size() / per_day;
  double season_mean = 0;
  for (const auto& p : r.trajectory) season_mean += p.outdoor_c / static_cast<double>(r.trajectory.size());
  size_t best = 0;
  double best_gap = 1e9;
  for (size_t d = days * 2 / 3; d < days; ++d) {
    double mean = 0;
    for (size_t i = 0; i < per_day; ++i) mean += r.trajectory[d * per_day + i].outdoor_c / static_cast<double>(per_day);
    if (std::fabs(mean - season_mean) < best_gap) { best_gap = std::fabs(mean - season_mean); best = d; }
  }
  return best * per_day;
}

Status WriteFigureData(const std::string& dir, const std::vector<Job>& jobs, size_t per_day) {
  const SeasonView s = ViewOf(jobs, Season::kSummer), w = ViewOf(jobs, Season::kWinter);
  // Fig. 3: one summer day, air temperature and PMV, NFQ at each tr against RBC 22, 24, 26.
  std::vector<const Job*> day_jobs = {s.nfq[0], s.nfq[1], s.nfq[2]};
  for (const Job* r : s.rbc)
    if (r->label == "rbc:22" || r->label == "rbc:24" || r->label == "rbc:26") day_jobs.push_back(r);
  const size_t start = TypicalDayStart(s.nfq[0]->result, per_day);
  std::string day = "hour";
  for (const Job* j : day_jobs) day += fmt::format(" \"{}\" \"{}\"", j->label, j->label);
  day += "\n";
  for (size_t i = 0; i < per_day; ++i) {
    day += fmt::format("{:.3f}", static_cast<double>(i) * 24.0 / static_cast<double>(per_day));
    for (const Job* j : day_jobs) {
      const auto& p = j->result.trajectory[start + i];
      day += fmt::format(" {:.3f} {:.4f}", p.air_c, p.pmv);
    }
    day += "\n";
  }
  if (Status st = WriteText(dir + "/fig3_day.dat", day); !st.ok()) return st;
  // Fig. 4: daily mean squared TD error.
  std::string td = "# day winter_tr0 winter_tr0.5 winter_tr1 summer_tr0 summer_tr0.5 summer_tr1\n";
  const size_t n = std::max(w.nfq[0]->result.daily_msatd.size(), s.nfq[0]->result.daily_msatd.size());
  for (size_t d = 0; d < n; ++d) {
    td += fmt::format("{}", d + 1);
    for (const SeasonView* v : {&w, &s})
      for (size_t t = 0; t < kTradeoffCount; ++t) {
        const auto& series = v->nfq[t]->result.daily_msatd;
        td += d < series.size() ? fmt::format(" {:.6f}", series[d]) : " NaN";
      }
    td += "\n";
  }
  if (Status st = WriteText(dir + "/fig4_td.dat", td); !st.ok()) return st;
  // Fig. 5: energy against comfort.
  std::string ec = "# season controller energy_kwh mean_abs_pmv\n";
  for (const Job& j : jobs)
    ec += fmt::format("{} \"{}\" {:.3f} {:.4f}\n", ToString(j.season), j.label, j.result.total.energy_kwh,
                      j.result.total.mean_abs_pmv);
  return WriteText(dir + "/fig5_energy_comfort.dat", ec);
}

constexpr const char* kGnuplotScript = R"gp(set terminal pngcairo size 1100,700 font ",10"
set datafile separator whitespace
set key outside right

set output "fig3_day.png"
set multiplot layout 2,1 title "Fig. 3: a typical summer day once learned (NFQ against fixed set-points)"
set ylabel "air temperature (C)"
set xrange [0:24]
plot for [i=0:5] "fig3_day.dat" using 1:(column(2+2*i)) with lines lw 2 title columnhead(2+2*i)
set ylabel "PMV"
set xlabel "hour"
plot for [i=0:5] "fig3_day.dat" using 1:(column(3+2*i)) with lines lw 2 title columnhead(3+2*i)
unset multiplot

set output "fig4_td.png"
set title "Fig. 4: daily mean squared TD error of the learning controller"
set xlabel "day of the season"
set ylabel "mean squared TD"
set logscale y
set xrange [*:*]
plot "fig4_td.dat" using 1:2 with lines title "winter tr=0", "" using 1:3 with lines title "winter tr=0.5", \
     "" using 1:4 with lines title "winter tr=1", "" using 1:5 with lines title "summer tr=0", \
     "" using 1:6 with lines title "summer tr=0.5", "" using 1:7 with lines title "summer tr=1"
unset logscale y

set output "fig5_energy_comfort.png"
set multiplot layout 1,2 title "Fig. 5: energy against comfort"
set xlabel "electricity (kWh)"
set ylabel "mean |PMV| (occupied)"
unset key
set title "winter"
plot "fig5_energy_comfort.dat" using ($3):(strcol(1) eq "winter" ? $4 : 1/0) with points pt 7 ps 1.5, \
     "" using ($3):(strcol(1) eq "winter" ? $4 : 1/0):2 with labels offset 0,1 font ",8"
set title "summer"
plot "fig5_energy_comfort.dat" using ($3):(strcol(1) eq "summer" ? $4 : 1/0) with points pt 7 ps 1.5, \
     "" using ($3):(strcol(1) eq "summer" ? $4 : 1/0):2 with labels offset 0,1 font ",8"
unset multiplot
)gp";

std::vector<std::string> RenderPlots(const std::string& dir) {
  if (!WriteText(dir + "/figures.gp", kGnuplotScript).ok()) return {};
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return {};
  const std::string cmd = fmt::format("cd '{}' && gnuplot figures.gp 2>gnuplot.log", dir);
  if (std::system(cmd.c_str()) != 0) return {};
  return {dir + "/fig3_day.png", dir + "/fig4_td.png", dir + "/fig5_energy_comfort.png"};
}

}  // namespace

Result<Table1Summary> RunTable1(const Table1Options& o) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return Status::IoError(fmt::format("cannot create {}: {}", o.out_dir, ec.message()));
  std::vector<Job> jobs = PlanJobs();
  RunJobs(o, jobs);
  for (const Job& j : jobs)
    if (!j.status.ok()) return j.status;
  Table1Summary summary;
  summary.json_path = o.out_dir + "/table1.json";
  summary.markdown_path = o.out_dir + "/table1.md";
  if (Status s = WriteFigureData(o.out_dir, jobs, StepsPerDay(o)); !s.ok()) return s;
  summary.plots = RenderPlots(o.out_dir);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (Status s = WriteJson(summary.json_path, BuildJson(o, jobs)); !s.ok()) return s;
  if (Status s = WriteText(summary.markdown_path, BuildMarkdown(o, jobs, summary.wall_seconds)); !s.ok()) return s;
  return summary;
}

}  // namespace plugtherm::sim::experiment
