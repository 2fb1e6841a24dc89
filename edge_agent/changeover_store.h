// The automatic changeover's evidence in the state directory (changeover.json), so that an agent
// restarted after a crash or a power cut resumes it ([device] changeover = "auto"): the side, how
// long it has been kept, and the evidence for and against it. Written atomically after every
// step; read back through control::ValidateChangeoverEvidence.
#pragma once

#include <optional>
#include <string>

#include "core/control/changeover.h"

namespace plugtherm::edge {

inline constexpr const char* kChangeoverFile = "changeover.json";

// Empty when the file does not exist; an error naming the file and the field when it breaks a rule.
Result<std::optional<control::ChangeoverEvidence>> LoadChangeoverEvidence(const std::string& path);
Status SaveChangeoverEvidence(const std::string& path, const control::ChangeoverEvidence& e);

}  // namespace plugtherm::edge
