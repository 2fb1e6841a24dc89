#include "edge_agent/home_assistant/user_settings.h"

#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"

namespace plugtherm::edge {

Result<UserSettings> LoadUserSettings(const std::string& path, const control::SetpointBounds& bounds) {
  UserSettings u;
  std::ifstream in(path);
  if (!in) return u;
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  auto fail = [&](const std::string& why) { return Status::Corruption(fmt::format("{}: {}", path, why)); };
  if (!j.is_object() || !j.contains("mode") || !j["mode"].is_string()) return fail("not a settings object with a mode");
  auto mode = ParseMode(j["mode"].get<std::string>());
  if (!mode.ok()) return fail(mode.status().message());
  u.mode = *mode;
  if (j.contains("tradeoff") && !j["tradeoff"].is_null()) {
    if (!j["tradeoff"].is_number() || !(j["tradeoff"].get<double>() >= 0 && j["tradeoff"].get<double>() <= 1))
      return fail("tradeoff must be 0..1");
    u.tradeoff = j["tradeoff"].get<double>();
  }
  if (j.contains("manual_c") && !j["manual_c"].is_null()) {
    auto target = ParseTargetTemperature(j["manual_c"].dump(), bounds);
    if (!target.ok()) return fail(target.status().message());
    if (!j.contains("manual_until") || !j["manual_until"].is_number_integer()) return fail("manual_c needs manual_until");
    u.manual_c = *target;
    u.manual_until = j["manual_until"].get<LocalSeconds>();
  }
  return u;
}

Status SaveUserSettings(const std::string& path, const UserSettings& u) {
  nlohmann::json j = {{"mode", ToString(u.mode)},
                      {"tradeoff", u.tradeoff ? nlohmann::json(*u.tradeoff) : nlohmann::json(nullptr)},
                      {"manual_c", u.manual_c ? nlohmann::json(*u.manual_c) : nlohmann::json(nullptr)},
                      {"manual_until", u.manual_until}};
  return WriteFileAtomically(path, j.dump() + "\n");
}

}  // namespace plugtherm::edge
