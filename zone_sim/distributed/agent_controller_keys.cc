#include "zone_sim/distributed/agent_controller_keys.h"

#include <fmt/format.h>
#include <toml++/toml.h>

namespace plugtherm::sim::distributed {

Result<std::string> AgentControllerKeys(const std::string& user_text, const std::string& source,
                                        const control::ComfortAssumptions& comfort) {
  toml::table table;
  try {
    table = toml::parse(user_text, source);
  } catch (const toml::parse_error& e) {
    return Status::InvalidArgument(fmt::format("{} line {}: {}", source, e.source().begin.line, e.description()));
  }
  // Top-level keys before any table of the user's, where TOML wants them.
  std::string head;
  if (!table.contains("summer_first_month")) head += fmt::format("summer_first_month = {}\n", comfort.summer_first_month);
  if (!table.contains("summer_last_month")) head += fmt::format("summer_last_month = {}\n", comfort.summer_last_month);
  return head + user_text;
}

}  // namespace plugtherm::sim::distributed
