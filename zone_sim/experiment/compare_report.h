// A comparison's results as JSON (every seed's value, seeds recorded) and as Markdown.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "zone_sim/experiment/compare.h"

namespace plugtherm::sim::experiment {

nlohmann::json CompareToJson(const CompareResult& r);
std::string CompareToMarkdown(const CompareResult& r);

}  // namespace plugtherm::sim::experiment
