// A DDS participant with its publisher and subscriber, and typed writers and readers on
// plugtherm's topics (topics.h). Fast DDS stays behind this header: callers see the generated
// message types only.
//
// The participant comes from the XML profile named by FASTRTPS_DEFAULT_PROFILES_FILE (or the
// profile_file option) when there is one; otherwise from a built-in loopback configuration that
// sends nothing off this machine: built-in transports off, UDPv4 whitelisted to 127.0.0.1 (plus
// shared memory with PLUGTHERM_DDS_TRANSPORT=shm+udp). Entities are created in order, every
// result is checked, and the destructor deletes them in reverse. Errors are Status values;
// nothing throws.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "core/dds/domain.h"
#include "core/dds/topics.h"
#include "core/util/status.h"

namespace plugtherm::dds {

struct NodeOptions {
  int domain_id = 0;  // 0..kMaxDomainId (domain.h)
  std::string name = "plugtherm";
  std::string profile_file;  // empty: FASTRTPS_DEFAULT_PROFILES_FILE, else the loopback default
  // DDS-Security (core/dds/security.h): empty security_dir is off; identity names the folder's
  // participant; write_partitions are the zones it writes for and read_partitions the zones it
  // reads (empty: "*", every zone); its signed permissions must grant both.
  std::string security_dir;
  std::string identity;
  std::vector<std::string> write_partitions;
  std::vector<std::string> read_partitions;
  // The Setpoint deadline in milliseconds (0: none; at most kMaxCommandDeadlineMs): this node's
  // Setpoint writers promise a sample of each zone at least that often, and its Setpoint readers
  // ask for one. DDS matches a reader only with writers promising at least as often as it asks,
  // so a device asks for no less than its agent offers (edge::SetpointDeadlineMs).
  int64_t command_deadline_ms = 0;
  // The link's timing preset by name (LinkTiming: loopback, lan, wifi); empty: loopback without
  // a profile, lan with one.
  std::string link;
};

// 60 days: more than the longest an agent may promise (1001 hour-long steps and a retrain).
inline constexpr int64_t kMaxCommandDeadlineMs = int64_t{60} * 24 * 3600 * 1000;

namespace detail {
struct WriterEntity;  // a Fast DDS DataWriter, owned by its Node
struct ReaderEntity;  // a Fast DDS DataReader, owned by its Node
}  // namespace detail

// Writers and readers are handles: copies share one entity, which lives as long as the Node
// that made it (use neither after the Node is gone). T is one of dds::Messages.
template <typename T>
class Writer {
 public:
  Status Write(const T& sample);
  int MatchedReaders() const;
  // Waits until at least n readers matched; false on timeout.
  bool WaitForReaders(int n, std::chrono::milliseconds timeout) const;

 private:
  friend class Node;
  explicit Writer(detail::WriterEntity* e) : entity_(e) {}
  detail::WriterEntity* entity_;
};

template <typename T>
class Reader {
 public:
  // Takes the next valid sample, skipping disposals and, with security on, samples whose zone_id
  // is not among their writer's partitions; false when none is waiting.
  bool Take(T& out);
  // The same, and `writer` names who wrote it (its GUID, for logs of refused samples).
  bool Take(T& out, std::string& writer);
  // Blocks until a sample is unread or the timeout passes.
  bool Wait(std::chrono::milliseconds timeout);
  int MatchedWriters() const;
  // Whether the writer `writer` (a GUID from Take) is matched and alive: false once its process
  // has stopped announcing itself for its discovery lease (killed, frozen or cut off; LinkTiming).
  // Only a reader from Node::MakeWatchReader watches; any other's answer is false.
  bool WriterAlive(const std::string& writer) const;
  // Whether `zone`'s latest sample is older than the node's command deadline: set when the
  // deadline passes without a sample of a zone this reader has taken before, cleared by the
  // zone's next Take. Only a watch reader of a node with a command deadline tells; any other's
  // answer is false.
  bool Late(const std::string& zone) const;

 private:
  friend class Node;
  explicit Reader(detail::ReaderEntity* e) : entity_(e) {}
  detail::ReaderEntity* entity_;
};

class Node {
 public:
  static Result<std::unique_ptr<Node>> Create(const NodeOptions& options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // On T's topic with T's QoS (TopicTraits<T>); T's type is registered once per node.
  template <typename T>
  Result<Writer<T>> MakeWriter();
  template <typename T>
  Result<Reader<T>> MakeReader();
  // A reader that receives only the samples whose zone_id equals `zone_id` (a content-filtered
  // topic, filtered at the writers), so N agents on one domain do not each receive N zones.
  template <typename T>
  Result<Reader<T>> MakeZoneReader(const std::string& zone_id);
  // A reader that also watches its writers' liveliness (Reader::WriterAlive; a plain reader's
  // says false). It requests a finite lease, so it matches only writers that offer one: every
  // plugtherm writer does (LinkTiming), another vendor's default writer does not. On Setpoint, a
  // node with a command deadline also tells a zone whose agent stopped deciding (Reader::Late).
  template <typename T>
  Result<Reader<T>> MakeWatchReader();

  // The names (NodeOptions::name) of the other participants on the domain that begin with
  // `prefix`, sorted, each once: those discovered and not gone, i.e. neither left nor silent for
  // their discovery lease (LinkTiming). How trainers find each other (trainer_service/zone_assignment.h).
  std::vector<std::string> PeerNames(const std::string& prefix) const;

 private:
  struct Impl;
  explicit Node(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace plugtherm::dds
