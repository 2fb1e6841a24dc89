#include "core/util/zone_id.h"

#include <algorithm>
#include <fmt/format.h>

namespace plugtherm {
namespace {

bool Allowed(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
}

}  // namespace

Status ValidateZoneId(const std::string& zone_id) {
  if (zone_id.empty()) return Status::InvalidArgument("zone_id is empty");
  if (zone_id.size() > kMaxZoneIdLength)
    return Status::InvalidArgument(fmt::format("zone_id of {} characters: at most {}", zone_id.size(), kMaxZoneIdLength));
  if (!std::all_of(zone_id.begin(), zone_id.end(), Allowed))
    return Status::InvalidArgument(fmt::format("zone_id '{}': only letters, digits, '_', '-' and '.'", zone_id));
  for (const char* pair : {"__", "._", "_."})
    if (zone_id.find(pair) != std::string::npos)
      return Status::InvalidArgument(
          fmt::format("zone_id '{}': '{}' (no '_' doubled or beside '.': a '.' is written '__' in Home Assistant's ids)", zone_id, pair));
  return Status::Ok();
}

std::string ZoneIdToken(const std::string& zone_id) {
  std::string token;
  for (char c : zone_id) token += c == '.' ? std::string("__") : std::string(1, c);
  return token;
}

}  // namespace plugtherm
