// The one place that touches Fast DDS: a participant with its publisher and subscriber, and
// typed writers and readers on plugtherm's topics.
//
// The participant comes from the XML profile named by FASTRTPS_DEFAULT_PROFILES_FILE (or the
// profile_file option) when there is one; otherwise from a built-in loopback configuration that
// sends nothing off this machine: built-in transports off, UDPv4 whitelisted to 127.0.0.1
// (plus shared memory with PLUGTHERM_DDS_TRANSPORT=shm+udp). Entities are created in order, every result is checked, and the destructor
// deletes them in reverse. Errors are Status values; nothing throws.
#pragma once

#include <chrono>
#include <memory>
#include <thread>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "core/dds/qos_presets.h"
#include "core/dds/security.h"
#include "core/util/status.h"

namespace plugtherm::dds {

struct NodeOptions {
  int domain_id = 0;
  std::string name = "plugtherm";
  std::string profile_file;  // empty: FASTRTPS_DEFAULT_PROFILES_FILE, else the loopback default
  // DDS-Security (core/dds/security.h): empty security_dir is off; identity names the folder's
  // participant; write_partitions are the zones it writes for (empty: "*", every zone).
  std::string security_dir;
  std::string identity;
  std::vector<std::string> write_partitions;
};

// Domain id from PLUGTHERM_DOMAIN_ID, or fallback.
int DomainFromEnvironment(int fallback);

template <typename T>
class Writer {
 public:
  explicit Writer(eprosima::fastdds::dds::DataWriter* w) : writer_(w) {}
  Status Write(const T& sample) {
    T copy = sample;
    return writer_->write(&copy) ? Status::Ok() : Status::IoError("dds: write failed");
  }
  int MatchedReaders() const {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return s.current_count;
  }
  // Waits until at least n readers matched; false on timeout.
  bool WaitForReaders(int n, std::chrono::milliseconds timeout) const;

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
};

template <typename T>
class Reader {
 public:
  // scopes: with security on, the writers' zones (a sample for another zone is skipped).
  explicit Reader(eprosima::fastdds::dds::DataReader* r, const WriterScopes* scopes = nullptr) : reader_(r), scopes_(scopes) {}
  // Takes the next valid sample, skipping disposals; false when none is waiting.
  bool Take(T& out) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && (scopes_ == nullptr || scopes_->Allows(info.sample_identity.writer_guid(), out.zone_id())))
        return true;
    }
    return false;
  }
  // Blocks until a sample is unread or the timeout passes.
  bool Wait(std::chrono::milliseconds timeout) {
    return reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) / 1000.0));
  }
  int MatchedWriters() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return s.current_count;
  }

 private:
  eprosima::fastdds::dds::DataReader* reader_;
  const WriterScopes* scopes_;
};

class Node {
 public:
  static Result<std::unique_ptr<Node>> Create(const NodeOptions& options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // PubSubType is the fastddsgen type support of T; the type is registered once per node.
  template <typename T, typename PubSubType>
  Result<Writer<T>> MakeWriter(const std::string& topic, QosPreset preset) {
    auto t = TopicFor(topic, new PubSubType());
    if (!t.ok()) return t.status();
    auto* w = publisher_->create_datawriter(*t, WriterQos(preset));
    if (w == nullptr) return Status::Internal("dds: cannot create a writer on " + topic);
    return Writer<T>(w);
  }
  template <typename T, typename PubSubType>
  Result<Reader<T>> MakeReader(const std::string& topic, QosPreset preset) {
    auto t = TopicFor(topic, new PubSubType());
    if (!t.ok()) return t.status();
    auto* r = subscriber_->create_datareader(*t, ReaderQos(preset));
    if (r == nullptr) return Status::Internal("dds: cannot create a reader on " + topic);
    return Reader<T>(r, scopes_.get());
  }
  // A reader that receives only the samples whose zone_id equals `zone_id` (a content-filtered
  // topic, filtered at the writers), so N agents on one domain do not each receive N zones.
  template <typename T, typename PubSubType>
  Result<Reader<T>> MakeZoneReader(const std::string& topic, QosPreset preset, const std::string& zone_id) {
    auto t = TopicFor(topic, new PubSubType());
    if (!t.ok()) return t.status();
    auto f = FilterFor(*t, zone_id);
    if (!f.ok()) return f.status();
    auto* r = subscriber_->create_datareader(*f, ReaderQos(preset));
    if (r == nullptr) return Status::Internal("dds: cannot create a filtered reader on " + topic);
    return Reader<T>(r, scopes_.get());
  }
  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }

 private:
  Node() = default;
  Result<eprosima::fastdds::dds::Topic*> TopicFor(const std::string& name, eprosima::fastdds::dds::TopicDataType* type);
  Result<eprosima::fastdds::dds::ContentFilteredTopic*> FilterFor(eprosima::fastdds::dds::Topic* topic,
                                                                  const std::string& zone_id);

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<eprosima::fastdds::dds::Topic*> topics_;
  std::vector<eprosima::fastdds::dds::ContentFilteredTopic*> filters_;
  std::unique_ptr<WriterScopes> scopes_;  // security on only; outlives the participant
};

template <typename T>
bool Writer<T>::WaitForReaders(int n, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (MatchedReaders() < n) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace plugtherm::dds
