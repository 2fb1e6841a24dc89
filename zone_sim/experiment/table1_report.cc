#include "zone_sim/experiment/table1_report.h"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <functional>

#include "zone_sim/experiment/report.h"

namespace plugtherm::sim::experiment {
namespace {

constexpr const char* kLearningNames[] = {"nfq-paper", "nfq", "pmv-rule"};

// The season's learning runs of the controller named `name` (one of kLearningNames).
const std::vector<const Table1Run*>& LearningRuns(const SeasonView& v, const std::string& name) {
  return name == "nfq-paper" ? v.nfq : name == "pmv-rule" ? v.rule : v.product;
}

nlohmann::json WithSavings(const SeasonView& v, const Table1Run* run) {
  nlohmann::json n = ToJson(run->result.total);
  n["energy_savings_pct"] = v.EnergySavings(run);
  n["comfort_savings_pct"] = v.ComfortSavings(run);
  return n;
}

// A learning run at kTable1Tradeoffs[t]: its KPIs, savings, dominating RBCs and share of the oracle's gains.
nlohmann::json LearningJson(const SeasonView& v, const Table1Run* run, size_t t) {
  const Table1Run* oracle = v.oracle[t];
  const double tr = kTable1Tradeoffs[t];
  nlohmann::json n = WithSavings(v, run);
  n["dominated_by"] = Dominating(v, run);
  n["share_of_oracle_energy_savings_pct"] = Share(v.EnergySavings(run), v.EnergySavings(oracle));
  n["share_of_oracle_comfort_savings_pct"] = Share(v.ComfortSavings(run), v.ComfortSavings(oracle));
  n["tradeoff_gain_pct"] = v.TradeoffGain(run, tr);
  n["share_of_oracle_tradeoff_gain_pct"] = Share(v.TradeoffGain(run, tr), v.TradeoffGain(oracle, tr));
  return n;
}

nlohmann::json PaperJson(size_t t, Season s) {
  const int si = s == Season::kWinter ? 0 : 1;
  const Table1PaperRow& p = kTable1Paper[t];
  return {{"retrains", p.retrains[si]}, {"msatd", p.msatd[si]}, {"energy_savings_pct", p.energy_pct[si]},
          {"comfort_savings_pct", p.comfort_pct[si]}};
}

nlohmann::json SeasonJson(const std::vector<Table1Run>& runs, Season s) {
  const SeasonView v = ViewOf(runs, s);
  nlohmann::json sj;
  sj["rbc_mean"] = {{"energy_kwh", v.rbc_energy}, {"mean_abs_pmv", v.rbc_pmv}};
  for (const Table1Run* r : v.rbc) sj["rbc"][r->label] = ToJson(r->result.total);
  sj["schedule"] = WithSavings(v, v.schedule);
  for (size_t t = 0; t < kTable1TradeoffCount; ++t) {
    const std::string key = fmt::format("{}", kTable1Tradeoffs[t]);
    nlohmann::json n = LearningJson(v, v.nfq[t], t);
    n["paper"] = PaperJson(t, s);
    sj["nfq-paper"][key] = n;
    sj["nfq"][key] = LearningJson(v, v.product[t], t);
    sj["pmv-rule"][key] = LearningJson(v, v.rule[t], t);
    sj["oracle"][key] = WithSavings(v, v.oracle[t]);
  }
  return sj;
}

std::string Pct(double v) { return FormatFinite(v, "{:+.1f} %"); }

std::string MarkdownIntro(const Table1Options& o, const SeasonView& w, const SeasonView& s, double wall_s) {
  std::string md = fmt::format("# Table 1 on {} with {}\n\n", o.building->name, std::filesystem::path(o.weather->epw().name).filename().string());
  md += fmt::format("Seed {}; {}; winter 1 Jan - 31 Mar, summer 1 Jun - 31 Aug, 10-minute steps, occupied {}. "
                    "Savings are against the mean of the fixed set-points 20..27 C (energy {:.1f} / {:.1f} kWh, mean |PMV| "
                    "{:.3f} / {:.3f} winter / summer). Paper figures are for its Crete office in 2010, so only the pattern "
                    "compares. Made by `plugtherm-sim table1` in {:.0f} s.\n\n",
                    o.seed, o.days > 0 ? fmt::format("first {} days of each season", o.days) : "whole seasons",
                    o.building->occupancy.week.ToString(), w.rbc_energy, s.rbc_energy,
                    w.rbc_pmv, s.rbc_pmv, wall_s);
  return md;
}

// One row per learning controller and trade-off: the winter run, the summer run and the paper's row.
struct LearningRow {
  const char* name;
  size_t t;
  const Table1Run *winter, *summer;
  const Table1PaperRow& paper;
};

std::string LearningRows(const SeasonView& w, const SeasonView& s, const std::function<std::string(const LearningRow&)>& row) {
  std::string md;
  for (const char* name : kLearningNames)
    for (size_t t = 0; t < kTable1TradeoffCount; ++t)
      md += row({name, t, LearningRuns(w, name)[t], LearningRuns(s, name)[t], kTable1Paper[t]});
  return md;
}

std::string LearningTable(const SeasonView& w, const SeasonView& s) {
  return "## Learning performance\n\n| controller | tradeoff | retrains (w / s) | paper | MSATD (w / s) | paper |\n|---|---|---|---|---|---|\n" +
         LearningRows(w, s, [](const LearningRow& r) {
           const Kpis &wk = r.winter->result.total, &sk = r.summer->result.total;
           return fmt::format("| {} | {} | {} / {} | {:.0f} / {:.0f} | {:.4f} / {:.4f} | {:.4f} / {:.4f} |\n", r.name,
                              kTable1Tradeoffs[r.t], wk.retrains, sk.retrains, r.paper.retrains[0], r.paper.retrains[1],
                              wk.msatd, sk.msatd, r.paper.msatd[0], r.paper.msatd[1]);
         });
}

// The fixed set-points better in both than the winter and then the summer run, or "none".
std::string DominatingText(const SeasonView& w, const Table1Run* wr, const SeasonView& s, const Table1Run* sr) {
  auto dom = Dominating(w, wr);
  auto dom_s = Dominating(s, sr);
  dom.insert(dom.end(), dom_s.begin(), dom_s.end());
  return dom.empty() ? "none" : fmt::format("{}", fmt::join(dom, ", "));
}

std::string ControlTable(const SeasonView& w, const SeasonView& s) {
  return "\n## Control performance\n\n| controller | tradeoff | energy savings (w / s) | paper | comfort savings (w / s) | paper | RBCs better in both |\n|---|---|---|---|---|---|---|\n" +
         LearningRows(w, s, [&](const LearningRow& r) {
           return fmt::format("| {} | {} | {} / {} | {:+.1f} / {:+.1f} % | {} / {} | {:+.1f} / {:+.1f} % | {} |\n", r.name,
                              kTable1Tradeoffs[r.t], Pct(w.EnergySavings(r.winter)), Pct(s.EnergySavings(r.summer)),
                              r.paper.energy_pct[0], r.paper.energy_pct[1], Pct(w.ComfortSavings(r.winter)),
                              Pct(s.ComfortSavings(r.summer)), r.paper.comfort_pct[0], r.paper.comfort_pct[1],
                              DominatingText(w, r.winter, s, r.summer));
         });
}

// A learning run's trade-off gain as a share of the oracle's, printed.
std::string GainShare(const SeasonView& v, const Table1Run* run, size_t t) {
  const double tr = kTable1Tradeoffs[t];
  return Pct(Share(v.TradeoffGain(run, tr), v.TradeoffGain(v.oracle[t], tr)));
}

std::string OracleTable(const SeasonView& w, const SeasonView& s) {
  std::string md = "\n## Against the oracle (MPC that knows the model and the weather, same actions and cost)\n\n"
        "The trade-off gain is tr x energy savings + (1 - tr) x comfort savings, the objective each "
        "controller was given; the share is the learning controller's gain over the oracle's.\n\n"
        "| tradeoff | oracle energy savings (w / s) | oracle comfort savings (w / s) | oracle trade-off gain (w / s) | nfq-paper share (w / s) | nfq share (w / s) |\n|---|---|---|---|---|---|\n";
  for (size_t t = 0; t < kTable1TradeoffCount; ++t) {
    const double tr = kTable1Tradeoffs[t];
    md += fmt::format("| {} | {} / {} | {} / {} | {} / {} | {} / {} | {} / {} |\n", tr, Pct(w.EnergySavings(w.oracle[t])),
                      Pct(s.EnergySavings(s.oracle[t])), Pct(w.ComfortSavings(w.oracle[t])), Pct(s.ComfortSavings(s.oracle[t])),
                      Pct(w.TradeoffGain(w.oracle[t], tr)), Pct(s.TradeoffGain(s.oracle[t], tr)), GainShare(w, w.nfq[t], t),
                      GainShare(s, s.nfq[t], t), GainShare(w, w.product[t], t), GainShare(s, s.product[t], t));
  }
  return md;
}

std::string EveryControllerTable(const std::vector<Table1Run>& runs) {
  std::string md = "\n## Every controller\n\n| season | controller | energy kWh | kWh/m2 | mean abs PMV | share abs PMV > 0.5 | > 0.75 | discomfort K h | retrains | terminal events |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (Season season : kTable1Seasons) {
    for (const Table1Run& j : runs) {
      if (j.season != season) continue;
      const Kpis& k = j.result.total;
      md += fmt::format("| {} | {} | {:.1f} | {:.2f} | {:.3f} | {:.3f} | {:.3f} | {:.1f} | {} | {} |\n", ToString(season), j.label,
                        k.energy_kwh, k.energy_kwh_m2, k.mean_abs_pmv, k.frac_abs_pmv_gt_0_5, k.frac_abs_pmv_gt_0_75,
                        k.discomfort_kh, k.retrains, k.terminal_events);
    }
  }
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

// Fig. 3: one summer day, air temperature and PMV, NFQ at each tr against RBC 22, 24, 26.
std::string DayData(const SeasonView& s, size_t per_day) {
  std::vector<const Table1Run*> day_runs = {s.nfq[0], s.nfq[1], s.nfq[2]};
  for (const Table1Run* r : s.rbc)
    if (r->label == "rbc:22" || r->label == "rbc:24" || r->label == "rbc:26") day_runs.push_back(r);
  const size_t start = TypicalDayStart(s.nfq[0]->result, per_day);
  std::string day = "hour";
  for (const Table1Run* j : day_runs) day += fmt::format(" \"{}\" \"{}\"", j->label, j->label);
  day += "\n";
  for (size_t i = 0; i < per_day; ++i) {
    day += fmt::format("{:.3f}", static_cast<double>(i) * 24.0 / static_cast<double>(per_day));
    for (const Table1Run* j : day_runs) {
      const auto& p = j->result.trajectory[start + i];
      day += fmt::format(" {:.3f} {:.4f}", p.air_c, p.pmv);
    }
    day += "\n";
  }
  return day;
}

// Fig. 4: daily mean squared TD error.
std::string TdData(const SeasonView& w, const SeasonView& s) {
  std::string td = "# day winter_tr0 winter_tr0.5 winter_tr1 summer_tr0 summer_tr0.5 summer_tr1\n";
  const size_t n = std::max(w.nfq[0]->result.daily_msatd.size(), s.nfq[0]->result.daily_msatd.size());
  for (size_t d = 0; d < n; ++d) {
    td += fmt::format("{}", d + 1);
    for (const SeasonView* v : {&w, &s})
      for (size_t t = 0; t < kTable1TradeoffCount; ++t) {
        const auto& series = v->nfq[t]->result.daily_msatd;
        td += d < series.size() ? fmt::format(" {:.6f}", series[d]) : " NaN";
      }
    td += "\n";
  }
  return td;
}

// Fig. 5: energy against comfort.
// The family a run is drawn in, Fig. 5's legend: the learning controller's name, "oracle",
// "schedule" or "fixed".
std::string FamilyOf(const Table1Run& run) {
  switch (run.controller.kind) {
    case controllers::ControllerSpec::Kind::kFixed: return "fixed";
    case controllers::ControllerSpec::Kind::kSchedule: return "schedule";
    case controllers::ControllerSpec::Kind::kOracle: return "oracle";
    case controllers::ControllerSpec::Kind::kNfq: return control::ToString(run.controller.variant);
  }
  return "?";
}

bool HasTradeoff(const Table1Run& run) {
  using Kind = controllers::ControllerSpec::Kind;
  return run.controller.kind == Kind::kNfq || run.controller.kind == Kind::kOracle;
}

// Fig. 5's data, two gnuplot index blocks per season: every run (family, trade-off or -1 for
// those that have none, energy, mean |PMV|), then the fixed set-points on the season's Pareto
// front (none cheaper is as comfortable), in order of energy, with their set-points.
std::string EnergyComfortData(const std::vector<Table1Run>& runs) {
  std::string ec;
  for (Season season : kTable1Seasons) {
    ec += fmt::format("# {}: family tradeoff energy_kwh mean_abs_pmv\n", ToString(season));
    for (const Table1Run& j : runs)
      if (j.season == season)
        ec += fmt::format("{} {} {:.3f} {:.4f}\n", FamilyOf(j), HasTradeoff(j) ? j.tradeoff() : -1.0,
                          j.result.total.energy_kwh, j.result.total.mean_abs_pmv);
    ec += fmt::format("\n\n# {}: fixed set-points on the Pareto front: energy_kwh mean_abs_pmv setpoint_c\n",
                      ToString(season));
    for (const Table1Run* f : FixedParetoFront(ViewOf(runs, season)))
      ec += fmt::format("{:.3f} {:.4f} {:g}\n", f->result.total.energy_kwh, f->result.total.mean_abs_pmv,
                        f->controller.setpoint_c);
    ec += "\n\n";
  }
  return ec;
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
set terminal pngcairo size 1200,760 font ",10"
set multiplot layout 1,2 title "Fig. 5: energy against comfort (colour: controller; symbol: trade-off; line: the fixed set-points' Pareto front)"
set xlabel "electricity (kWh)"
set ylabel "mean |PMV| (occupied)"
set grid
families = "nfq nfq-paper pmv-rule oracle schedule"
colours = "#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd"
trpt(t) = t < 0 ? 13 : (t == 0 ? 7 : (t == 1 ? 5 : 9))
set key inside top left box opaque samplen 1 spacing 1.1
do for [season = 0:1] {
  set title (season == 0 ? "winter" : "summer")
  if (season == 1) { unset key }
  plot "fig5_energy_comfort.dat" index 2*season+1 using 1:2 with linespoints lw 2 pt 6 ps 1.4 lc rgb "gray50" title "fixed set-point", \
       "" index 2*season+1 using 1:2:(sprintf("%g C", $3)) with labels left offset 1,0.4 font ",8" textcolor rgb "gray30" notitle, \
       "" index 2*season using (strcol(1) eq "fixed" ? $3 : 1/0):4 with points pt 6 ps 1.2 lc rgb "gray70" notitle, \
       for [i=1:words(families)] "" index 2*season using (strcol(1) eq word(families, i) ? $3 : 1/0):4:(trpt($2)) \
           with points pt variable ps 1.8 lc rgb word(colours, i) notitle, \
       for [i=1:words(families)] NaN with points pt 7 ps 1.8 lc rgb word(colours, i) title word(families, i), \
       NaN with points pt 7 lc rgb "black" title "tr = 0", NaN with points pt 9 lc rgb "black" title "tr = 0.5", \
       NaN with points pt 5 lc rgb "black" title "tr = 1"
}
unset multiplot
)gp";

}  // namespace

nlohmann::json Table1ToJson(const Table1Options& o, const std::vector<Table1Run>& runs) {
  nlohmann::json j;
  j["building"] = o.building->name;
  j["weather"] = o.weather->epw().name;
  j["seed"] = o.seed;
  j["tariff"] = tariff::BillingSource(o.tariff);
  j["days"] = o.days;
  for (Season s : kTable1Seasons) j["seasons"][ToString(s)] = SeasonJson(runs, s);
  return j;
}

std::string Table1ToMarkdown(const Table1Options& o, const std::vector<Table1Run>& runs, double wall_s) {
  const SeasonView w = ViewOf(runs, Season::kWinter), s = ViewOf(runs, Season::kSummer);
  return MarkdownIntro(o, w, s, wall_s) + LearningTable(w, s) + ControlTable(w, s) + OracleTable(w, s) +
         EveryControllerTable(runs) +
         "\n## Figures\n\n![Fig. 3](fig3_day.png)\n\n![Fig. 4](fig4_td.png)\n\n![Fig. 5](fig5_energy_comfort.png)\n";
}

Status WriteTable1FigureData(const std::string& dir, const std::vector<Table1Run>& runs, size_t per_day) {
  const SeasonView s = ViewOf(runs, Season::kSummer), w = ViewOf(runs, Season::kWinter);
  if (Status st = WriteText(dir + "/fig3_day.dat", DayData(s, per_day)); !st.ok()) return st;
  if (Status st = WriteText(dir + "/fig4_td.dat", TdData(w, s)); !st.ok()) return st;
  return WriteText(dir + "/fig5_energy_comfort.dat", EnergyComfortData(runs));
}

std::string_view Table1GnuplotScript() { return kGnuplotScript; }

std::vector<std::string> Table1PlotFiles() { return {"fig3_day.png", "fig4_td.png", "fig5_energy_comfort.png"}; }

}  // namespace plugtherm::sim::experiment
