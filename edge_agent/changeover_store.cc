#include "edge_agent/changeover_store.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"

namespace plugtherm::edge {
namespace {

nlohmann::json OptionalTime(const std::optional<LocalSeconds>& t) { return t ? nlohmann::json(*t) : nlohmann::json(nullptr); }

// A time that may be null; false when it is neither null nor a whole number.
bool ReadOptionalTime(const nlohmann::json& j, const char* name, std::optional<LocalSeconds>& out) {
  const auto it = j.find(name);
  if (it == j.end() || it->is_null()) return true;
  if (!it->is_number_integer()) return false;
  out = it->get<LocalSeconds>();
  return true;
}

}  // namespace

Result<std::optional<control::ChangeoverEvidence>> LoadChangeoverEvidence(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && !ec) return std::optional<control::ChangeoverEvidence>();
  std::ifstream in(path);
  if (ec || !in) return Status::IoError(fmt::format("{}: cannot read", path));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  auto fail = [&](const std::string& why) { return Status::Corruption(fmt::format("{}: {}", path, why)); };
  if (!j.is_object()) return fail("not a JSON object");
  control::ChangeoverEvidence e;
  if (!j.contains("side") || !j["side"].is_string() || (j["side"] != "heat" && j["side"] != "cool"))
    return fail("side must be \"heat\" or \"cool\"");
  e.cooling = j["side"] == "cool";
  for (auto [name, field] : {std::pair{"far_s", &e.far_s}, std::pair{"current_s", &e.current_s}}) {
    if (!j.contains(name) || !j[name].is_number()) return fail(fmt::format("{} missing or not a number", name));
    *field = j[name].get<double>();
  }
  if (!j.contains("changes") || !j["changes"].is_number_integer()) return fail("changes missing or not a whole number");
  e.changes = j["changes"].get<int64_t>();
  if (!ReadOptionalTime(j, "last_time", e.last_time)) return fail("last_time is not a whole number of seconds");
  if (!ReadOptionalTime(j, "changed_at", e.changed_at)) return fail("changed_at is not a whole number of seconds");
  if (Status s = control::ValidateChangeoverEvidence(e); !s.ok()) return fail(s.message());
  return std::optional<control::ChangeoverEvidence>(e);
}

Status SaveChangeoverEvidence(const std::string& path, const control::ChangeoverEvidence& e) {
  const nlohmann::json j = {{"side", e.cooling ? "cool" : "heat"}, {"far_s", e.far_s},
                            {"current_s", e.current_s},          {"changes", e.changes},
                            {"last_time", OptionalTime(e.last_time)}, {"changed_at", OptionalTime(e.changed_at)}};
  return WriteFileAtomically(path, j.dump() + "\n");
}

}  // namespace plugtherm::edge
