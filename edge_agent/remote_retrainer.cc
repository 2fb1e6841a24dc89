#include "edge_agent/remote_retrainer.h"

#include <chrono>

#include "core/dds/conversions.h"

namespace plugtherm::edge {

EdgeAgent::RemoteRetrainer::RemoteRetrainer(EdgeAgent& agent) : agent_(agent), fallback_(agent.config_.controller) {}

Result<learning::QModel> EdgeAgent::RemoteRetrainer::Retrain(const control::RetrainRequest& r,
                                                           const std::vector<control::Transition>& ts) {
  if (auto answer = Ask(r)) {
    ++agent_.remote_answered_;
    agent_.trainer_reachable_ = true;
    return std::move(*answer);
  }
  ++agent_.remote_fallbacks_;
  return fallback_.Retrain(r, ts);
}

std::optional<learning::QModel> EdgeAgent::RemoteRetrainer::Ask(const control::RetrainRequest& r) {
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(agent_.config_.remote_timeout_s * 1000));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Requests are volatile: one written before a trainer has matched is lost, and we would wait
  // out the whole timeout for nothing (a trainer that has just started, or restarted).
  agent_.requests_->WaitForReaders(1, timeout);
  const msg::TrainRequest request = dds::ToMessage(r, agent_.digest_);
  if (Status s = agent_.requests_->Write(request); !s.ok()) {
    agent_.LogLine("train request not sent: " + s.message());
    return std::nullopt;
  }
  int matched = agent_.requests_->MatchedReaders();
  while (std::chrono::steady_clock::now() < deadline) {
    // A trainer that matched after the write (one just started, or restarted, while a dead
    // one was still counted) never got it: send it again rather than wait out the timeout.
    // A trainer that gets it twice answers twice, the same model; the second is ignored.
    if (const int now = agent_.requests_->MatchedReaders(); now != matched) {
      if (now > matched) (void)agent_.requests_->Write(request);
      matched = now;
    }
    agent_.faults_.At("retrain", static_cast<int64_t>(r.request_id));
    agent_.models_->Wait(std::chrono::milliseconds(20));
    if (auto answer = agent_.TakeAnswer(r)) return answer;
    if (agent_.TakeRefusal(r.request_id)) {
      ++agent_.remote_refused_;
      return std::nullopt;
    }
    // The trainer serves a request only once its book holds every transition it names, so
    // the resends its watermarks ask for must go out while we wait.
    agent_.DrainWatermarks();
  }
  if (agent_.trainer_reachable_) agent_.LogLine("trainer did not answer in time; training locally");
  agent_.trainer_reachable_ = false;
  return std::nullopt;
}

}  // namespace plugtherm::edge
