#include "core/dds/fastdds_qos.h"

namespace plugtherm::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {

constexpr int32_t kTrainingSamplesPerZone = 20000;  // > 4 months of 10-minute steps unacknowledged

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

fdds::DataWriterQos WriterQos(QosPreset p, const LinkTiming& timing) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  Apply(p, q);
  auto ms = [](int v) { return eprosima::fastrtps::Duration_t(v / 1000, static_cast<uint32_t>(v % 1000) * 1000000u); };
  // A sample lost in a burst (64 zones answering one step) is repaired after the next
  // heartbeat: 3 s by Fast DDS's default, far less here, so a lockstep run does not stall on one
  // lost packet.
  q.reliable_writer_qos().times.heartbeatPeriod = ms(timing.heartbeat_ms);
  q.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 1000000);
  q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = ms(timing.liveliness_lease_ms);
  q.liveliness().announcement_period = ms(timing.liveliness_lease_ms / 3);
  return q;
}

fdds::DataReaderQos ReaderQos(QosPreset p, bool watch) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  Apply(p, q);
  if (watch) {
    // Compatible with every writer's offered lease (at most the LAN's); a dead writer shows within it.
    q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = eprosima::fastrtps::Duration_t(kLanTiming.liveliness_lease_ms / 1000, 0);
  }
  return q;
}

}  // namespace plugtherm::dds
