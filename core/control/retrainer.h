// Who retrains the Q model when the decision cycle says it is due: the embedded NFQ trainer in
// the same process, or (edge_agent/) the trainer service over DDS with the embedded one as the
// fallback. A retrain is a pure function of its request, so every retrainer given the same
// request returns the same weights, and a distributed run reproduces an in-process one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/control/controller_config.h"
#include "core/control/transition.h"
#include "core/learning/bellman_target.h"
#include "core/learning/nfq_trainer.h"
#include "core/learning/q_model.h"
#include "core/util/status.h"

namespace plugtherm::control {

struct RetrainRequest {
  std::string zone_id;
  uint64_t request_id = 0;
  int64_t up_to_seq = 0;      // train on the zone's transitions 1..up_to_seq
  double tradeoff = 0.5;
  uint64_t init_seed = 0;     // seeds fresh weights when the NFQ config does not warm start
  uint64_t base_version = 0;  // the version of base_model; the retrained model is base_version + 1
  learning::QModel base_model;
};

class Retrainer {
 public:
  virtual ~Retrainer() = default;
  // `transitions` holds at least 1..up_to_seq of the zone, in order. An error leaves the
  // caller's model as it was.
  virtual Result<learning::QModel> Retrain(const RetrainRequest& request, const std::vector<Transition>& transitions) = 0;
};

// The NFQ retrain itself: costs recomputed from the raw energy and PMV with a scaler replayed
// over the transitions, features rebuilt, then NFQ (config.nfq) from the base model.
Result<learning::QModel> RetrainNfq(const ControllerConfig& config, const RetrainRequest& request,
                                    const std::vector<Transition>& transitions);

// The frame (centre and clamp range, learning/bellman_target.h) of the targets `model` was
// trained toward on transitions 1..trained_up_to_seq, as RetrainNfq builds that batch: the frame
// the decision cycle's TD errors are measured in. The empty frame (nothing centred or clamped)
// when there is no such batch (an untrained model).
learning::TargetFrame TargetFrameOf(const ControllerConfig& config, const learning::QModel& model,
                                    const std::vector<Transition>& transitions, int64_t trained_up_to_seq,
                                    double tradeoff);

class EmbeddedRetrainer final : public Retrainer {
 public:
  explicit EmbeddedRetrainer(ControllerConfig config) : config_(std::move(config)) {}
  Result<learning::QModel> Retrain(const RetrainRequest& request, const std::vector<Transition>& transitions) override {
    return RetrainNfq(config_, request, transitions);
  }

 private:
  ControllerConfig config_;
};

}  // namespace plugtherm::control
