#include "core/dds/fastdds_qos.h"

#include <algorithm>
#include <fmt/format.h>

namespace plugtherm::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {

constexpr int32_t kTrainingSamplesPerZone = 20000;  // > 4 months of 10-minute steps unacknowledged

eprosima::fastrtps::Duration_t Ms(int64_t v) {
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(v / 1000), static_cast<uint32_t>(v % 1000) * 1000000u);
}

template <typename Qos>
void ApplyDeadline(QosPreset p, int64_t deadline_ms, Qos& q) {
  if (p == QosPreset::kCommand && deadline_ms > 0) q.deadline().period = Ms(deadline_ms);
}

template <typename Qos>
void Apply(QosPreset p, Qos& q) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = p == QosPreset::kLatched ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  if (p == QosPreset::kTrainingData) {
    q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    q.resource_limits().max_samples_per_instance = kTrainingSamplesPerZone;
  } else {
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 1;
    q.resource_limits().max_samples_per_instance = 1;
  }
  q.resource_limits().max_instances = 0;  // unlimited zones
  q.resource_limits().max_samples = 0;    // unlimited in total
}

}  // namespace

Result<LinkTiming> LinkTimingNamed(const std::string& name, const std::string& what) {
  std::string names;
  for (const LinkTiming& t : kLinkTimings) {
    if (name == t.name) return t;
    names += fmt::format("{}{}", names.empty() ? "" : ", ", t.name);
  }
  return Status::InvalidArgument(fmt::format("{} '{}' is not a link (one of: {})", what, name, names));
}

const char* ToString(QosPreset p) {
  switch (p) {
    case QosPreset::kLatestState: return "latest_state (reliable, volatile, keep_last 1)";
    case QosPreset::kCommand: return "command (reliable, volatile, keep_last 1)";
    case QosPreset::kTrainingData: return "training_data (reliable, volatile, keep_all)";
    case QosPreset::kRequest: return "request (reliable, volatile, keep_last 1)";
    case QosPreset::kLatched: return "latched (reliable, transient_local, keep_last 1)";
  }
  return "unknown";
}

fdds::DataWriterQos WriterQos(QosPreset p, const LinkTiming& timing, int64_t deadline_ms) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  Apply(p, q);
  ApplyDeadline(p, deadline_ms, q);
  // A sample lost in a burst (64 zones answering one step) is repaired after the next
  // heartbeat: 3 s by Fast DDS's default, far less here, so a lockstep run does not stall on one
  // lost packet.
  q.reliable_writer_qos().times.heartbeatPeriod = Ms(timing.heartbeat_ms);
  q.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 1000000);
  q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = Ms(timing.liveliness_lease_ms);
  q.liveliness().announcement_period = Ms(timing.liveliness_lease_ms / 3);
  return q;
}

fdds::DataReaderQos ReaderQos(QosPreset p, bool watch, int64_t deadline_ms) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  Apply(p, q);
  ApplyDeadline(p, deadline_ms, q);
  if (watch) {
    // Compatible with every writer's offered lease (at most the longest link's); a dead writer shows within its own.
    int longest = 0;
    for (const LinkTiming& t : kLinkTimings) longest = std::max(longest, t.liveliness_lease_ms);
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = Ms(longest);
  }
  return q;
}

}  // namespace plugtherm::dds
