// plugtherm-trainer's node: stores every zone's transitions in one SQLite Transitions Book,
// publishes per zone the highest contiguous sequence it holds (so agents resend what it
// lacks), and answers TrainRequests with latched ModelUpdates. Requests are served by a pool of
// workers, one zone at a time per worker, so a slow zone does not hold up the others; a
// request waits until the book holds every transition it names. Restart-safe: the book and the
// model registry are files, and at start it republishes every zone's watermark.
//
// A building may run several trainers (--id each). They find each other by DDS discovery
// (Node::PeerNames) and split the zones by one stated rule (zone_assignment.h): a trainer
// answers the requests of, and publishes the watermarks of, the zones it serves only. Each stores
// every transition it hears, so when a trainer dies (its discovery lease ends) the survivors that
// take its zones over already hold their books, and the watermark a new owner publishes makes
// each agent resend whatever it lacks: no transition is lost. Requests of a dead trainer's zones
// sent before the survivors notice go unanswered and their agents train locally.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/control/controller_config.h"
#include "core/dds/dds_node.h"
#include "core/dds/topics.h"
#include "core/learning/nfq_trainer.h"
#include "core/storage/model_registry.h"
#include "core/storage/transitions_book.h"
#include "core/util/fault_points.h"

namespace plugtherm::trainer {

inline constexpr int kSettleMs = 1000;
// How often every served zone's watermark goes out again (TrainerService::RepeatWatermarks):
// an agent that matched late waits at most this long to hear it.
inline constexpr std::chrono::seconds kWatermarkRepeat{2};

struct TrainerConfig {
  int domain_id = 0;
  std::string profile_file;
  std::string link;          // dds::LinkTiming by name; empty: lan with a profile, else loopback
  std::string security_dir;  // DDS-Security folder (identity "trainer"); empty: off
  std::string state_dir = ".";
  int workers = 2;
  // This trainer's name among the building's trainers (ValidateTrainerId); its participant is
  // kTrainerPeerPrefix + id.
  std::string id = "trainer";
  // How long after start it listens for the other trainers before it serves any zone, so that
  // trainers started together do not both answer a zone's first request; requests wait
  // meanwhile. plugtherm-trainer sets kSettleMs when given an --id, and 0 without one (a lone
  // trainer serves at once, as before there were several).
  int settle_ms = 0;
  bool exit_with_parent = false;  // stop when the process that started us is gone (co-simulation)
  // The agents' learning settings (variant, network, NFQ; --controller and --controller-config,
  // the edge's loader). Requests whose LearningConfigDigest differs are refused.
  control::ControllerConfig controller = control::PresetConfig(control::ControllerVariant::kNfq);
};

class TrainerService {
 public:
  static Result<std::unique_ptr<TrainerService>> Create(const TrainerConfig& config);
  ~TrainerService();
  void Run(const std::atomic<bool>& stop);
  // Samples refused as received (dds::CheckReceived, dds::FromMessage): logged, never acted on.
  int64_t refused_samples() const { return refused_samples_; }

 private:
  explicit TrainerService(TrainerConfig config);
  Status Start();
  void StoreTransitions();
  void CollectRequests();
  bool Refuse(const msg::TrainRequest& request);
  void DispatchReady();
  void PublishWatermark(const std::string& zone);
  // Follows the live trainers; when the set (or settling) changes, takes up the zones it now serves.
  void FollowPeers();
  // Republishes, once a second, the watermark of each zone it serves whose book has a gap, so a
  // gap left when the transitions stop (the end of a run) is still resent.
  void RemindGaps();
  // Republishes the watermark of every zone it serves each kWatermarkRepeat. Watermarks are
  // volatile (core/dds/topics.h), so this is how an agent that matched after the last change
  // (a restart, a trainer that came back, a book that was lost) hears where its zone stands.
  void RepeatWatermarks();
  bool Serves(const std::string& zone) const;
  void Worker();
  void Train(const msg::TrainRequest& request, storage::TransitionsBook& book);

  TrainerConfig config_;
  uint64_t digest_ = 0;  // LearningConfigDigest(config_.controller)
  std::unique_ptr<storage::TransitionsBook> book_;
  std::unique_ptr<storage::ModelRegistry> registry_;
  std::mutex registry_mutex_;
  std::unique_ptr<dds::Node> node_;
  std::optional<dds::Reader<msg::Transition>> transitions_;
  std::optional<dds::Reader<msg::TrainRequest>> requests_;
  std::optional<dds::Writer<msg::ModelUpdate>> models_;
  std::optional<dds::Writer<msg::TrainRefusal>> refusals_;
  std::optional<dds::Writer<msg::BookWatermark>> watermarks_;
  std::map<std::string, int64_t> contiguous_;      // per zone, main thread only
  bool book_failing_ = false;                      // the last batch was refused (a full disk)
  std::map<std::string, msg::TrainRequest> waiting_;  // latest request per zone not yet runnable
  std::set<std::string> gapped_;  // zones whose book holds transitions past a gap (main thread)
  std::chrono::steady_clock::time_point last_gap_reminder_;
  std::chrono::steady_clock::time_point last_repeat_;
  bool twin_seen_ = false;  // a participant with this trainer's own id, last time we looked
  int64_t refused_samples_ = 0;  // samples that broke their rule as received (dds::CheckReceived)
  std::vector<std::string> group_;  // live trainers' ids, sorted, this one's included; empty while settling
  std::chrono::steady_clock::time_point started_;

  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<msg::TrainRequest> queue_;
  std::map<std::string, bool> busy_;
  bool shutting_down_ = false;
  std::vector<std::thread> workers_;
  FaultPoints faults_;  // PLUGTHERM_TRAINER_FAULTS, for crash tests
};

}  // namespace plugtherm::trainer
