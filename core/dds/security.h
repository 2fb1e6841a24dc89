// DDS-Security (Fast DDS's builtin.PKI-DH, builtin.Access-Permissions, builtin.AES-GCM-GMAC) for
// one participant, from a security folder laid out by deploy/security/make-pki.sh:
//
//   DIR/ca.cert.pem         identity CA and permissions CA
//   DIR/governance.p7s      the domain's governance, signed by the CA
//   DIR/<identity>/cert.pem key.pem permissions.p7s
//
// Identities are named by role: edge-<zone id>, trainer, dash, sim.
//
// Zone scoping: permissions grant writing by topic and partition, so with security on every
// writer is in the partitions of the zones it writes for (an edge agent: its own zone; the
// simulator: every zone; the trainer: "*", all of them), and every reader is in "*". Content
// filters on zone_id work as before. Access control refuses a writer in a partition its signed
// permissions do not grant, locally and at every remote reader; WriterScopes then refuses a
// sample whose zone_id is not among its writer's partitions, so zone A's agent cannot speak for
// zone B in a sample either. Without security no partition is set (the default partition), so a
// run without --security is unchanged.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include "core/util/status.h"

namespace plugtherm::dds {

inline constexpr const char* kTrainerIdentity = "trainer";
inline constexpr const char* kDashIdentity = "dash";
inline constexpr const char* kSimIdentity = "sim";
// The identity of the edge agent of `zone_id`.
std::string EdgeIdentity(const std::string& zone_id);

// One property of the participant QoS (name, value).
struct SecurityProperty {
  std::string name;
  std::string value;
};

// The participant properties that turn on authentication, access control and encryption for
// `identity`, with every file as an absolute file:// URI (Fast DDS reads the path after "file://"). NotFound names the first missing file;
// InvalidArgument an empty folder or an identity that is not a plain name.
Result<std::vector<SecurityProperty>> SecurityProperties(const std::string& dir, const std::string& identity);

// The one check of a security folder, wherever it comes in (flag or config key `key`): empty is
// "security off"; otherwise every file `identity` needs must be there.
Status CheckSecurityDir(const std::string& dir, const std::string& identity, const std::string& key);

// Adds `identity`'s properties to `participant`, puts `publisher` in `write_partitions` ("*"
// when empty) and `subscriber` in "*".
Status ApplySecurity(const std::string& dir, const std::string& identity, const std::vector<std::string>& write_partitions,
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
