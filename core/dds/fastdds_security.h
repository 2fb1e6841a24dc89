// Inside core/dds only: DDS-Security applied to Fast DDS entities (security.h has the contract
// and the file layout).
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include "core/dds/security.h"
#include "core/util/status.h"

namespace plugtherm::dds {

// Adds `identity`'s properties to `participant`, puts `publisher` in `write_partitions` and
// `subscriber` in `read_partitions` ("*" when empty).
Status ApplySecurity(const std::string& dir, const std::string& identity, const std::vector<std::string>& write_partitions,
                     const std::vector<std::string>& read_partitions,
                     eprosima::fastdds::dds::DomainParticipantQos& participant, eprosima::fastdds::dds::PublisherQos& publisher,
                     eprosima::fastdds::dds::SubscriberQos& subscriber);

// With security on, the zones each writer may speak for: its publisher's partitions, learnt from
// discovery (which Fast DDS notifies before it pairs the writer with any reader, and only for
// writers whose permissions allowed those partitions). A participant's listener.
class WriterScopes : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  // True when `writer` is in a partition that names (or matches, "*") zone_id. A writer not
  // discovered is refused.
  bool Allows(const eprosima::fastrtps::rtps::GUID_t& writer, const std::string& zone_id) const;

 private:
  mutable std::mutex mu_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::vector<std::string>> partitions_;
};

}  // namespace plugtherm::dds
