#include "trainer_service/trainer_service.h"

#include <algorithm>
#include <filesystem>
#include <unistd.h>
#include <fmt/format.h>

#include "core/control/learning_digest.h"
#include "core/dds/security.h"
#include "core/control/retrainer.h"
#include "core/dds/conversions.h"
#include "core/storage/state_dir.h"
#include "core/learning/q_model_codec.h"
#include "core/util/console.h"
#include "trainer_service/zone_assignment.h"

namespace plugtherm::trainer {
namespace {
void Log(const std::string& line) { PrintErr("plugtherm-trainer: {}\n", line); }
}  // namespace

TrainerService::TrainerService(TrainerConfig config)
    : config_(std::move(config)), digest_(control::LearningConfigDigest(config_.controller)) {}

Result<std::unique_ptr<TrainerService>> TrainerService::Create(const TrainerConfig& config) {
  if (config.workers < 1 || config.workers > 64) return Status::InvalidArgument("trainer: workers outside 1..64");
  if (Status s = ValidateTrainerId(config.id); !s.ok()) return Status::InvalidArgument("trainer: --id: " + s.message());
  if (config.settle_ms < 0 || config.settle_ms > 60000) return Status::InvalidArgument("trainer: settle_ms outside 0..60000");
  if (Status s = control::ValidateControllerConfig(config.controller); !s.ok()) return Status::InvalidArgument("trainer: " + s.message());
  if (!config.link.empty())
    if (auto link = dds::LinkTimingNamed(config.link, "trainer: --link"); !link.ok()) return link.status();
  std::unique_ptr<TrainerService> t(new TrainerService(config));
  if (Status s = t->Start(); !s.ok()) return s;
  return t;
}

TrainerService::~TrainerService() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    shutting_down_ = true;
  }
  queue_cv_.notify_all();
  for (auto& w : workers_) w.join();
}

Status TrainerService::Start() {
  auto stores = storage::OpenStateDir(config_.state_dir);
  if (!stores.ok()) return stores.status();
  book_ = std::move(stores->book);
  registry_ = std::move(stores->registry);
  faults_ = FaultPoints::FromEnvironment("PLUGTHERM_TRAINER_FAULTS", "trainer", config_.state_dir);
  if (!faults_.empty()) book_->SetBeforeCommitHook([this](int64_t seq) { faults_.At("book", seq); });
  started_ = std::chrono::steady_clock::now();
  auto node = dds::Node::Create({config_.domain_id, kTrainerPeerPrefix + config_.id, config_.profile_file, config_.security_dir, dds::kTrainerIdentity,
                                 {}, {}, 0, config_.link});
  if (!node.ok()) return node.status();
  node_ = std::move(node).value();
  auto ts = node_->MakeReader<msg::Transition>();
  auto rq = node_->MakeReader<msg::TrainRequest>();
  auto md = node_->MakeWriter<msg::ModelUpdate>();
  auto wm = node_->MakeWriter<msg::BookWatermark>();
  auto rf = node_->MakeWriter<msg::TrainRefusal>();
  for (const Status& s : {ts.status(), rq.status(), md.status(), wm.status(), rf.status()})
    if (!s.ok()) return s;
  refusals_ = *rf;
  transitions_ = *ts;
  requests_ = *rq;
  models_ = *md;
  watermarks_ = *wm;

  // Restart: once settled, FollowPeers tells every zone it serves what the book holds. Its last
  // model is not republished: each agent resumes its own from its registry, and an answer it did
  // not ask for now would change what it decides (models reach an agent only as the answer to its
  // request).
  auto zones = book_->Zones();
  if (!zones.ok()) return zones.status();
  for (const std::string& z : *zones) {
    auto c = book_->ContiguousSeq(z);
    if (!c.ok()) return c.status();
    contiguous_[z] = *c;
  }
  if (!zones->empty()) Log(fmt::format("resumed with {} zones in the book", zones->size()));
  FollowPeers();
  Log(fmt::format("serving learning configuration digest {:016x}", digest_));
  for (int i = 0; i < config_.workers; ++i) workers_.emplace_back([this] { Worker(); });
  return Status::Ok();
}

void TrainerService::PublishWatermark(const std::string& zone) {
  msg::BookWatermark w;
  w.zone_id(zone);
  w.contiguous_seq(contiguous_[zone]);
  if (Status s = watermarks_->Write(w); !s.ok()) Log("watermark not sent: " + s.message());
}

namespace {
// Whether trainer `id` serves `zone` among `group` (empty while settling: nobody does yet).
bool ServedBy(const std::string& id, const std::string& zone, const std::vector<std::string>& group) {
  return !group.empty() && OwnerOf(zone, group) == id;
}
}  // namespace

bool TrainerService::Serves(const std::string& zone) const { return ServedBy(config_.id, zone, group_); }

void TrainerService::FollowPeers() {
  std::vector<std::string> group;
  if (std::chrono::steady_clock::now() - started_ >= std::chrono::milliseconds(config_.settle_ms)) {
    group.push_back(config_.id);
    const std::string prefix = kTrainerPeerPrefix;
    bool twin = false;
    for (const std::string& name : node_->PeerNames(prefix)) {
      const std::string id = name.substr(prefix.size());
      if (id == config_.id) twin = true;
      else group.push_back(id);
    }
    if (twin && !twin_seen_)
      Log(fmt::format("another participant is named {}{}: a trainer with the same --id serves the same zones "
                      "(or this one's predecessor, until its lease ends)", prefix, config_.id));
    twin_seen_ = twin;
    std::sort(group.begin(), group.end());
  }
  if (group == group_) return;
  const std::vector<std::string> before = std::move(group_);
  group_ = std::move(group);
  int serving = 0;
  for (const auto& [zone, seq] : contiguous_) {
    const bool now = Serves(zone);
    serving += now;
    // Taken over (or served since the restart): the agent resends what this book lacks.
    if (now && !ServedBy(config_.id, zone, before)) PublishWatermark(zone);
  }
  // Requests held while settling: those of zones served here are refused now if they must be.
  for (auto it = waiting_.begin(); it != waiting_.end();)
    it = Serves(it->first) && (!before.empty() || !Refuse(it->second)) ? std::next(it) : waiting_.erase(it);
  std::string ids;
  for (const std::string& id : group_) ids += " " + id;
  Log(fmt::format("trainers{}: this one serves {} of the {} zones it knows", ids, serving, contiguous_.size()));
}

void TrainerService::RemindGaps() {
  const auto now = std::chrono::steady_clock::now();
  if (gapped_.empty() || now - last_gap_reminder_ < std::chrono::seconds(1)) return;
  last_gap_reminder_ = now;
  for (const std::string& zone : gapped_)
    if (Serves(zone)) PublishWatermark(zone);
}

void TrainerService::RepeatWatermarks() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_repeat_ < kWatermarkRepeat) return;
  last_repeat_ = now;
  for (const auto& [zone, seq] : contiguous_)
    if (Serves(zone)) PublishWatermark(zone);
}

void TrainerService::StoreTransitions() {
  std::vector<control::Transition> batch;
  msg::Transition m;
  while (transitions_->Take(m)) {
    auto t = dds::FromMessage(m);
    if (!t.ok()) {
      ++refused_samples_;
      Log("refused " + t.status().message());
      continue;
    }
    batch.push_back(std::move(t).value());
  }
  if (batch.empty()) return;
  if (Status s = book_->AppendAll(batch); !s.ok()) {
    Log("book: " + s.message() + " (the agents resend what the watermark lacks)");
    book_failing_ = true;
    return;
  }
  if (book_failing_) Log("book: writing again");
  book_failing_ = false;
  std::map<std::string, bool> changed;
  for (const auto& t : batch) changed[t.zone_id] = true;
  for (const auto& [zone, unused] : changed) {
    const int64_t before = contiguous_[zone];
    auto c = book_->ContiguousSeq(zone);
    if (c.ok()) contiguous_[zone] = *c;
    // A gap: say so at once, so the agent resends what is missing.
    auto max = book_->MaxSeq(zone);
    const bool gap = max.ok() && *max > contiguous_[zone];
    if (gap) gapped_.insert(zone);
    else gapped_.erase(zone);
    if (Serves(zone) && (contiguous_[zone] != before || gap)) PublishWatermark(zone);
  }
}

void TrainerService::CollectRequests() {
  msg::TrainRequest r;
  while (requests_->Take(r)) {
    if (Status s = dds::CheckReceived(r); !s.ok()) {
      ++refused_samples_;
      Log("refused " + s.message());
      continue;
    }
    // While settling every request waits (FollowPeers then keeps this trainer's own); after,
    // another trainer's zone is its to answer.
    if (group_.empty()) {
      waiting_[r.zone_id()] = r;
      continue;
    }
    if (!Serves(r.zone_id())) continue;
    if (!Refuse(r)) waiting_[r.zone_id()] = r;
  }
}

// A request from an agent with other learning settings: serving it would hand the agent weights
// that its own fallback would not have computed (or that it cannot decode), so say no, loudly,
// and tell the agent at once rather than let it wait out its timeout.
bool TrainerService::Refuse(const msg::TrainRequest& r) {
  if (r.config_digest() == digest_) return false;
  Log(fmt::format("request {} of zone {} refused: its learning configuration digest {:016x} is not the trainer's {:016x} "
                  "(start both with the same --controller-config)",
                  r.request_id(), r.zone_id(), r.config_digest(), digest_));
  msg::TrainRefusal refusal;
  refusal.zone_id(r.zone_id());
  refusal.request_id(r.request_id());
  refusal.agent_digest(r.config_digest());
  refusal.trainer_digest(digest_);
  if (Status s = refusals_->Write(refusal); !s.ok()) Log("refusal not sent: " + s.message());
  return true;
}

void TrainerService::DispatchReady() {
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    const msg::TrainRequest& r = it->second;
    if (group_.empty() || contiguous_[r.zone_id()] < r.up_to_seq()) {
      ++it;
      continue;
    }
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      queue_.push_back(r);
    }
    queue_cv_.notify_one();
    it = waiting_.erase(it);
  }
}

void TrainerService::Worker() {
  auto book = storage::TransitionsBook::Open(config_.state_dir + "/book.sqlite");
  if (!book.ok()) {
    Log("worker: " + book.status().message());
    return;
  }
  while (true) {
    msg::TrainRequest r;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      queue_cv_.wait(lock, [this] {
        if (shutting_down_) return true;
        for (const auto& q : queue_)
          if (!busy_[q.zone_id()]) return true;
        return false;
      });
      if (shutting_down_) return;
      auto it = std::find_if(queue_.begin(), queue_.end(), [this](const msg::TrainRequest& q) { return !busy_[q.zone_id()]; });
      r = *it;
      queue_.erase(it);
      busy_[r.zone_id()] = true;
    }
    Train(r, **book);
    {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      busy_[r.zone_id()] = false;
    }
    queue_cv_.notify_all();
  }
}

void TrainerService::Train(const msg::TrainRequest& m, storage::TransitionsBook& book) {
  auto request = dds::FromMessage(m, config_.controller.network);
  if (!request.ok()) {
    Log(fmt::format("request {} of zone {} refused: {}", m.request_id(), m.zone_id(), request.status().message()));
    return;
  }
  auto transitions = book.LoadRange(m.zone_id(), 1, m.up_to_seq());
  if (!transitions.ok()) {
    Log("book: " + transitions.status().message());
    return;
  }
  auto model = control::RetrainNfq(config_.controller, *request, *transitions);
  if (!model.ok()) {
    Log(fmt::format("retrain of zone {} failed: {}", m.zone_id(), model.status().message()));
    return;
  }
  faults_.At("retrain", m.request_id());
  const storage::StoredModel trained{m.zone_id(), m.base_version() + 1, m.up_to_seq(), learning::EncodeQModel(*model)};
  {
    std::lock_guard<std::mutex> lock(registry_mutex_);
    if (Status s = registry_->Save(trained); !s.ok())
      Log("registry: " + s.message());  // the model still goes out: the agent keeps its own copy
  }
  if (Status s = models_->Write(dds::ToMessage(trained, m.request_id())); !s.ok()) Log("model not sent: " + s.message());
}

void TrainerService::Run(const std::atomic<bool>& stop) {
  auto last_nudge = std::chrono::steady_clock::now();
  const pid_t parent = getppid();
  while (!stop.load()) {
    if (config_.exit_with_parent && getppid() != parent) {
      Log("parent process gone: stopping");
      return;
    }
    transitions_->Wait(std::chrono::milliseconds(20));
    FollowPeers();
    StoreTransitions();
    RemindGaps();
    RepeatWatermarks();
    CollectRequests();
    DispatchReady();
    // Requests still short of data: remind their agents what the book holds.
    if (!group_.empty() && !waiting_.empty() && std::chrono::steady_clock::now() - last_nudge > std::chrono::milliseconds(200)) {
      for (const auto& [zone, r] : waiting_) PublishWatermark(zone);
      last_nudge = std::chrono::steady_clock::now();
    }
  }
}

}  // namespace plugtherm::trainer
