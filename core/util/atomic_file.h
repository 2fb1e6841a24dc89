// A small file replaced whole or not at all: written to a temporary beside it, synced, renamed
// over it. For state a crash must not leave half-written (a power cut on a Pi).
#pragma once

#include <string>

#include "core/util/status.h"

namespace plugtherm {

// IoError naming the file when any step fails (the old file, if any, is then left as it was,
// and no temporary stays behind).
Status WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace plugtherm
