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

fdds::DataWriterQos WriterQos(QosPreset p) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  Apply(p, q);
  // A sample lost in a burst (64 zones answering one step) is repaired after the next
  // heartbeat: 3 s by default, 100 ms here, so a lockstep run does not stall on one lost packet.
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
  q.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 1000000);
  return q;
}

fdds::DataReaderQos ReaderQos(QosPreset p) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  Apply(p, q);
  return q;
}

}  // namespace plugtherm::dds
