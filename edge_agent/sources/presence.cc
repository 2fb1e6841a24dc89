#include "edge_agent/sources/presence.h"

#include <fmt/format.h>

#include "edge_agent/sources/reading_source.h"

namespace plugtherm::edge {

Result<std::optional<bool>> ParsePresence(const std::string& payload, const std::string& field) {
  auto value = ValueAtField(payload, field);  // a plain payload too: "home", "off"
  if (!value.ok()) return value.status();
  const nlohmann::json& j = *value;
  if (j.is_boolean()) return std::optional<bool>(j.get<bool>());
  if (j.is_number()) return std::optional<bool>(j.get<double>() > 0);
  if (!j.is_string()) return Status::InvalidArgument("presence is not a string, boolean or number");
  std::string s = j.get<std::string>();
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* home : {"home", "on", "true", "occupied", "detected", "1"})
    if (s == home) return std::optional<bool>(true);
  for (const char* away : {"not_home", "away", "off", "false", "clear", "unoccupied", "0"})
    if (s == away) return std::optional<bool>(false);
  for (const char* unknown : {"unknown", "unavailable"})
    if (s == unknown) return std::optional<bool>();
  return Status::InvalidArgument(
      fmt::format("presence '{}' is not one of home, not_home, on, off, unknown", s.substr(0, 32)));
}

Status PresenceState::Offer(const std::string& payload, const std::string& field, double at_s) {
  auto present = ParsePresence(payload, field);
  if (!present.ok()) return present.status();
  present_ = *present;
  at_s_ = at_s;
  return Status::Ok();
}

std::optional<bool> PresenceState::At(double now_s, double max_age_s) const {
  if (max_age_s > 0 && now_s - at_s_ > max_age_s) return std::nullopt;
  return present_;
}

}  // namespace plugtherm::edge
