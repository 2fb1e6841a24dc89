// Whether an edge agent takes a ModelUpdate. Models come from the network only as the answer to
// the agent's own open train request: for its zone, that request's id, exactly the request's
// base version + 1 (so no writer can jump the version ahead and lock later models out), trained
// on the transitions the request named, of the expected network shape, every value finite,
// checksum intact. Anything else is refused with the reason, and the agent keeps its model.
// (With DDS-Security on, only the trainer's identity may write ModelUpdate at all: its signed
// permissions, deploy/security/make-pki.sh.)
#pragma once

#include "core/control/retrainer.h"
#include "core/dds/topics.h"
#include "core/learning/q_model.h"
#include "core/util/status.h"

namespace plugtherm::edge {

Result<learning::QModel> AcceptModelUpdate(const msg::ModelUpdate& update, const control::RetrainRequest& request,
                                           const learning::MlpShape& expected);

}  // namespace plugtherm::edge
