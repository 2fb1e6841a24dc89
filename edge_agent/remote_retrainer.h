// The edge agent's retrainer: asks the trainer service and waits for the answer; when the trainer
// refuses or does not answer in time, the embedded trainer retrains instead. Both compute the
// same function of the request, so the result does not depend on which one answered. It works
// inside the agent's step (EdgeAgent's header describes the flow), on the agent's DDS endpoints.
#pragma once

#include <optional>
#include <vector>

#include "core/control/retrainer.h"
#include "edge_agent/edge_agent.h"

namespace plugtherm::edge {

class EdgeAgent::RemoteRetrainer final : public control::Retrainer {
 public:
  explicit RemoteRetrainer(EdgeAgent& agent);
  Result<learning::QModel> Retrain(const control::RetrainRequest& r, const std::vector<control::Transition>& ts) override;

 private:
  // The trainer's model for `r`; nothing when it was not sent, was refused or timed out.
  std::optional<learning::QModel> Ask(const control::RetrainRequest& r);

  EdgeAgent& agent_;
  control::EmbeddedRetrainer fallback_;
};

}  // namespace plugtherm::edge
