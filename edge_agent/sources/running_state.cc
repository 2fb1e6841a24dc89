#include "edge_agent/sources/running_state.h"

#include <cmath>
#include <fmt/format.h>

#include "edge_agent/sources/reading_source.h"

namespace plugtherm::edge {

Result<RunningReport> ParseRunning(const std::string& payload, const std::string& field) {
  auto value = ValueAtField(payload, field);  // a plain payload too: "heat", "idle", "ON"
  if (!value.ok()) return value.status();
  const nlohmann::json& j = *value;
  if (j.is_boolean()) return RunningReport{j.get<bool>(), std::nullopt};
  if (j.is_number()) return RunningReport{j.get<double>() > 0, std::nullopt};
  if (j.is_string()) {
    std::string s = j.get<std::string>();
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (s == "heat" || s == "heating") return RunningReport{true, false};
    if (s == "cool" || s == "cooling") return RunningReport{true, true};
    for (const char* on : {"on", "true", "1"})
      if (s == on) return RunningReport{true, std::nullopt};
    for (const char* off : {"idle", "off", "false", "0"})
      if (s == off) return RunningReport{false, std::nullopt};
    return Status::InvalidArgument(fmt::format("running state '{}' is not one of heat, cool, on, idle, off", s.substr(0, 32)));
  }
  return Status::InvalidArgument("running state is not a string, boolean or number");
}

Result<double> ReportTimeSeconds(const std::string& payload, const std::string& time_field) {
  auto value = ValueAtField(payload, time_field);
  if (!value.ok()) return value.status();
  if (!value->is_number() || !std::isfinite(value->get<double>()) || value->get<double>() < 0)
    return Status::InvalidArgument(fmt::format("device report time '{}' is not epoch milliseconds", time_field));
  return value->get<double>() / 1000.0;
}

void RunningState::RunUntil(double t_s) {
  if (t_s <= since_s_) return;
  if (running_.value_or(false)) accumulated_s_ += t_s - since_s_;
  since_s_ = t_s;
}

Status RunningState::Offer(const std::string& payload, const std::string& field, double at_s) {
  auto report = ParseRunning(payload, field);
  if (!report.ok()) return report.status();
  RunUntil(at_s);
  running_ = report->running;
  direction_ = report->running ? report->cooling : std::nullopt;
  if (direction_) ran_direction_ = direction_;
  return Status::Ok();
}

std::optional<bool> RunningState::TakeDirection() {
  const std::optional<bool> ran = ran_direction_;
  ran_direction_ = direction_;
  return ran;
}

double RunningState::TakeRunningSeconds(double now_s) {
  RunUntil(now_s);
  const double seconds = accumulated_s_;
  accumulated_s_ = 0;
  return seconds;
}

}  // namespace plugtherm::edge
