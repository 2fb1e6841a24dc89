#include "core/dds/fastdds_security.h"

#include <fnmatch.h>

namespace plugtherm::dds {

Status ApplySecurity(const std::string& dir, const std::string& identity, const std::vector<std::string>& write_partitions,
                     const std::vector<std::string>& read_partitions,
                     eprosima::fastdds::dds::DomainParticipantQos& participant, eprosima::fastdds::dds::PublisherQos& publisher,
                     eprosima::fastdds::dds::SubscriberQos& subscriber) {
  auto props = SecurityProperties(dir, identity);
  if (!props.ok()) return props.status();
  for (const SecurityProperty& p : *props) participant.properties().properties().emplace_back(p.name, p.value);
  if (write_partitions.empty()) publisher.partition().push_back("*");
  for (const std::string& z : write_partitions) publisher.partition().push_back(z.c_str());
  if (read_partitions.empty()) subscriber.partition().push_back("*");
  for (const std::string& z : read_partitions) subscriber.partition().push_back(z.c_str());
  return Status::Ok();
}

void WriterScopes::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                          eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
  std::lock_guard<std::mutex> lock(mu_);
  if (info.status == Status::REMOVED_WRITER)
    partitions_.erase(info.info.guid());
  else
    partitions_[info.info.guid()] = info.info.m_qos.m_partition.names();
}

bool WriterScopes::Allows(const eprosima::fastrtps::rtps::GUID_t& writer, const std::string& zone_id) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = partitions_.find(writer);
  if (it == partitions_.end()) return false;
  // Partitions match as Fast DDS matches them (fnmatch); zone ids hold no pattern character.
  for (const std::string& p : it->second)
    if (fnmatch(p.c_str(), zone_id.c_str(), 0) == 0) return true;
  return false;
}

}  // namespace plugtherm::dds
