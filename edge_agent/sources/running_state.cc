#include "edge_agent/sources/running_state.h"

#include <fmt/format.h>

#include "edge_agent/sources/reading_source.h"

namespace plugtherm::edge {

Result<bool> ParseRunning(const std::string& payload, const std::string& field) {
  auto value = ValueAtField(payload, field);  // a plain payload too: "heat", "idle", "ON"
  if (!value.ok()) return value.status();
  const nlohmann::json& j = *value;
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number()) return j.get<double>() > 0;
  if (j.is_string()) {
    std::string s = j.get<std::string>();
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* on : {"heat", "heating", "cool", "cooling", "on", "true", "1"})
      if (s == on) return true;
    for (const char* off : {"idle", "off", "false", "0"})
      if (s == off) return false;
    return Status::InvalidArgument(fmt::format("running state '{}' is not one of heat, cool, on, idle, off", s.substr(0, 32)));
  }
  return Status::InvalidArgument("running state is not a string, boolean or number");
}

Status RunningState::Offer(const std::string& payload, const std::string& field, int64_t now_s) {
  auto running = ParseRunning(payload, field);
  if (!running.ok()) return running.status();
  if (running_.value_or(false)) accumulated_s_ += static_cast<double>(now_s - since_s_);
  running_ = *running;
  since_s_ = now_s;
  return Status::Ok();
}

double RunningState::TakeRunningSeconds(int64_t now_s) {
  if (running_.value_or(false)) accumulated_s_ += static_cast<double>(now_s - since_s_);
  since_s_ = now_s;
  const double seconds = accumulated_s_;
  accumulated_s_ = 0;
  return seconds;
}

}  // namespace plugtherm::edge
