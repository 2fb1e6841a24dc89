#include "core/control/retrainer.h"

#include <algorithm>
#include <cstddef>

#include <fmt/format.h>

#include "core/control/training_set.h"

namespace plugtherm::control {
namespace {

// The NFQ samples of transitions 1..up_to_seq: those of the training window, costed with a
// scaler replayed over all of them. The caller checked up_to_seq <= size(), so it fits the
// iterator's difference type on 32-bit too.
std::vector<learning::TrainingSample> SamplesUpTo(const ControllerConfig& config, const std::vector<Transition>& transitions,
                                                  int64_t up_to_seq, double tradeoff) {
  const std::vector<Transition> batch(transitions.begin(), transitions.begin() + static_cast<std::ptrdiff_t>(up_to_seq));
  const CostModel cost = ReplayCostModel(batch, tradeoff);
  if (config.training_window_days <= 0) return BuildTrainingSet(batch, cost, config);
  const LocalSeconds after = batch.back().step_time - static_cast<LocalSeconds>(config.training_window_days) * 86400;
  const auto first = std::find_if(batch.begin(), batch.end(), [after](const Transition& t) { return t.step_time > after; });
  return BuildTrainingSet(std::vector<Transition>(first, batch.end()), cost, config);
}

}  // namespace

Result<learning::QModel> RetrainNfq(const ControllerConfig& config, const RetrainRequest& request,
                                    const std::vector<Transition>& transitions) {
  if (request.up_to_seq < 1 || static_cast<size_t>(request.up_to_seq) > transitions.size())
    return Status::InvalidArgument(fmt::format("retrain zone {}: up_to_seq {} but {} transitions", request.zone_id,
                                               request.up_to_seq, transitions.size()));
  if (transitions[static_cast<size_t>(request.up_to_seq) - 1].seq != request.up_to_seq)
    return Status::InvalidArgument(fmt::format("retrain zone {}: transitions are not 1..{}", request.zone_id, request.up_to_seq));
  const std::vector<learning::TrainingSample> samples =
      SamplesUpTo(config, transitions, request.up_to_seq, request.tradeoff);
  learning::QModel model = request.base_model;
  Random rng(request.init_seed);
  learning::NfqTrainer(config.nfq).Retrain(model, samples, rng, /*model_is_trained=*/true);
  return model;
}


learning::TargetFrame TargetFrameOf(const ControllerConfig& config, const learning::QModel& model,
                                    const std::vector<Transition>& transitions, int64_t trained_up_to_seq,
                                    double tradeoff) {
  const int64_t up_to = std::min(trained_up_to_seq, static_cast<int64_t>(transitions.size()));
  if (up_to < 1) return {};
  return learning::NfqTrainer(config.nfq).FrameOf(model, SamplesUpTo(config, transitions, up_to, tradeoff));
}

}  // namespace plugtherm::control
