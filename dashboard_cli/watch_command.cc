// `plugtherm-dash watch [--stale S] [--deadline S] [--timeout S]`: a live full-screen table, one
// row per zone; "gone" (and the row marked stale) once the zone's agent stops asserting its DDS
// liveliness; with --deadline, "late" once its Setpoints stop coming that often though the agent
// lives (stuck, not deciding). DDS pairs the dashboard only with agents promising at least
// that (edge::SetpointDeadlineMs; lockstep agents promise nothing): an agent whose Setpoints
// the dashboard does not hear says "unheard".
// q quits; a resize redraws; without a terminal (piped) it prints plain lines every second.
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <ncurses.h>
#include <string_view>
#include <unistd.h>

#include "core/util/cli_values.h"
#include "core/util/clock.h"
#include "dashboard_cli/commands.h"
#include "dashboard_cli/topic_tap.h"

namespace plugtherm::dash {
namespace {

using Clock = std::chrono::steady_clock;

struct WatchArgs {
  double stale_s = 30;
  double deadline_s = 0;  // 0: no Setpoint deadline asked
  double timeout_s = 0;
};

// Both taps of a watch: statuses with their writers' liveliness, and (with --deadline) Setpoints.
struct Taps {
  std::unique_ptr<TopicTap> status;
  std::unique_ptr<TopicTap> setpoints;  // null without --deadline
  const char* Agent(const std::string& zone) const {
    if (!status->ZoneWriterAlive(zone)) return "gone";
    if (!setpoints) return "alive";
    if (!setpoints->ZoneWriterAlive(zone)) return "unheard";
    return setpoints->ZoneLate(zone) ? "late" : "alive";
  }
};

struct Row {
  nlohmann::json status;
  Clock::time_point heard;
  int64_t td_day = -1;
  double td_abs_sum = 0;
  int64_t td_n = 0;
};

void Update(std::map<std::string, Row>& rows, const nlohmann::json& s) {
  Row& r = rows[s["zone_id"].get<std::string>()];
  r.status = s;
  r.heard = Clock::now();
  const int64_t day = s["time_s"].get<int64_t>() / 86400;
  if (day != r.td_day) { r.td_day = day; r.td_abs_sum = 0; r.td_n = 0; }
  if (!s["td_error"].is_null()) { r.td_abs_sum += std::fabs(s["td_error"].get<double>()); ++r.td_n; }
}

std::string Fmt(const nlohmann::json& v, const char* f) {
  return v.is_null() ? "-" : fmt::format(fmt::runtime(f), v.get<double>());
}

std::string Hhmm(int64_t seconds) {
  if (seconds <= 0) return "-";
  const CivilTime c = ToCivil(seconds);
  return fmt::format("{:02}-{:02} {:02}:{:02}", c.month, c.day, c.hour, c.minute);
}

const char* kHeader =
    "zone             air C   RH %    PMV  set C  source       eps  model   age h  last retrain  |TD| day  trainer  seen s  agent";

std::string Line(const std::string& zone, const Row& r, const char* agent) {
  const auto& s = r.status;
  const int64_t age = s["last_retrain_time_s"].get<int64_t>() > 0 ? s["time_s"].get<int64_t>() - s["last_retrain_time_s"].get<int64_t>() : -1;
  return fmt::format("{:<15} {:>6} {:>6} {:>6} {:>6}  {:<11} {:>5} {:>6} {:>7} {:>13} {:>9}  {:>7} {:>7.1f}  {}", zone,
                     Fmt(s["indoor_c"], "{:.1f}"), Fmt(s["indoor_rh_pct"], "{:.0f}"), Fmt(s["pmv"], "{:+.2f}"),
                     Fmt(s["setpoint_c"], "{:.1f}"), s["source"].get<std::string>(), Fmt(s["epsilon"], "{:.2f}"),
                     s["model_version"].dump(), age >= 0 ? fmt::format("{:.1f}", static_cast<double>(age) / 3600.0) : "-",
                     Hhmm(s["last_retrain_time_s"].get<int64_t>()), r.td_n ? fmt::format("{:.3f}", r.td_abs_sum / static_cast<double>(r.td_n)) : "-",
                     s["trainer_reachable"].get<bool>() ? "yes" : "no",
                     std::chrono::duration<double>(Clock::now() - r.heard).count(), agent);
}

void Draw(const std::map<std::string, Row>& rows, const Taps& taps, const WatchArgs& a, int domain) {
  erase();
  mvprintw(0, 0, "plugtherm-dash watch  domain %d  %zu zones  (q quits)", domain, rows.size());
  attron(A_UNDERLINE);
  mvprintw(2, 0, "%s", kHeader);
  attroff(A_UNDERLINE);
  int y = 3;
  for (const auto& [zone, r] : rows) {
    const char* agent = taps.Agent(zone);
    const bool stale = std::string_view(agent) != "alive" || std::chrono::duration<double>(Clock::now() - r.heard).count() > a.stale_s;
    const bool alert = r.status["failsafe_active"].get<bool>() || r.status["holding"].get<bool>();
    const int attr = stale ? (A_REVERSE | COLOR_PAIR(2)) : alert ? (A_BOLD | COLOR_PAIR(1)) : A_NORMAL;
    attron(attr);
    mvprintw(y++, 0, "%s", Line(zone, r, agent).c_str());
    attroff(attr);
  }
  refresh();
}

int RunWatch(const CommonOptions& common, const WatchArgs& a) {
  auto node = OpenNode(common, static_cast<int64_t>(std::ceil(a.deadline_s * 1000)));
  if (!node.ok()) return Fail(node.status());
  auto status = TopicTap::Open(**node, *FindTopic("agent_status"), "", true);
  if (!status.ok()) return Fail(status.status());
  Taps taps{std::move(status).value(), nullptr};
  if (a.deadline_s > 0) {
    auto setpoints = TopicTap::Open(**node, *FindTopic("setpoint"), "", true);
    if (!setpoints.ok()) return Fail(setpoints.status());
    taps.setpoints = std::move(setpoints).value();
  }
  std::map<std::string, Row> rows;
  const bool tty = isatty(STDOUT_FILENO) && isatty(STDIN_FILENO);
  const auto start = Clock::now();
  auto last_print = start;
  if (tty) {
    initscr();
    cbreak();
    noecho();
    nodelay(stdscr, TRUE);
    keypad(stdscr, TRUE);
    if (has_colors()) {
      start_color();
      init_pair(1, COLOR_YELLOW, COLOR_BLACK);
      init_pair(2, COLOR_RED, COLOR_BLACK);
    }
  }
  while (a.timeout_s == 0 || Clock::now() - start < std::chrono::duration<double>(a.timeout_s)) {
    for (const auto& s : taps.status->Poll(std::chrono::milliseconds(100))) Update(rows, s);
    if (taps.setpoints) taps.setpoints->Poll(std::chrono::milliseconds(0));  // Take clears a zone's late mark
    if (tty) {
      const int key = getch();
      if (key == 'q' || key == 'Q') break;
      Draw(rows, taps, a, common.domain_id);  // KEY_RESIZE lands here too: the next draw uses the new size
    } else if (Clock::now() - last_print > std::chrono::seconds(1)) {
      last_print = Clock::now();
      fmt::print("{}\n", kHeader);
      for (const auto& [zone, r] : rows) fmt::print("{}\n", Line(zone, r, taps.Agent(zone)));
      std::fflush(stdout);
    }
  }
  if (tty) endwin();
  return 0;
}

}  // namespace

void RegisterWatch(CLI::App& app, const std::shared_ptr<CommonOptions>& common) {
  auto a = std::make_shared<WatchArgs>();
  CLI::App* cmd = app.add_subcommand("watch", "live table of every zone (ncurses; plain lines when piped)");
  cmd->add_option("--stale", a->stale_s, "seconds without a status after which a row is marked stale")->check(cli::kFiniteNumber)->check(CLI::Range(0.0, 31536000.0));
  cmd->add_option("--deadline", a->deadline_s, "show an agent late once its Setpoints stop coming this often (seconds; 0: off)")
      ->check(cli::kFiniteNumber)->check(CLI::Range(0.0, static_cast<double>(dds::kMaxCommandDeadlineMs) / 1000.0));
  cmd->add_option("--timeout", a->timeout_s, "exit after S seconds")->check(cli::kFiniteNumber)->check(CLI::Range(0.0, 31536000.0));
  cmd->final_callback([common, a] { throw CLI::RuntimeError(RunWatch(*common, *a)); });
}

}  // namespace plugtherm::dash
