// The controller keys a distributed run gives its agents (their --config): the run's own
// --controller-config text, with the comfort months the in-process controllers use (the
// climate's warmest half-year, ScenarioInputs::Controller) for each of the two keys the text does
// not set, so an agent in a southern climate dresses its occupants as the in-process run does.
#pragma once

#include <string>

#include "core/control/comfort_assumptions.h"
#include "core/util/status.h"

namespace plugtherm::sim::distributed {

// `user_text`: a TOML document (a syntax error is refused, naming `source`).
Result<std::string> AgentControllerKeys(const std::string& user_text, const std::string& source,
                                        const control::ComfortAssumptions& comfort);

}  // namespace plugtherm::sim::distributed
