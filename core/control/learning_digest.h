// A fingerprint of the settings a retrain's result depends on. The agent sends it with every
// TrainRequest and the trainer refuses a request whose fingerprint is not its own: a trainer
// started with another network or NFQ setting would return weights the agent cannot decode or
// different ones, and until this check the agent then fell back to training locally in silence.
#pragma once

#include <cstdint>

#include "core/control/controller_config.h"

namespace plugtherm::control {

// FNV-1a 64 over a canonical text of the learning fields (learning_digest.cc lists them).
// Equal configurations give equal digests on every machine and in every process.
uint64_t LearningConfigDigest(const ControllerConfig& config);

}  // namespace plugtherm::control
