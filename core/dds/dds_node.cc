#include "core/dds/dds_node.h"

#include <cstdlib>
#include <fmt/format.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <mutex>

#include "core/util/zone_id.h"
#include "plugthermTypeObject.h"
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

namespace plugtherm::dds {
namespace fdds = eprosima::fastdds::dds;

int DomainFromEnvironment(int fallback) {
  const char* v = std::getenv("PLUGTHERM_DOMAIN_ID");
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long d = std::strtol(v, &end, 10);
  return (*end == '\0' && d >= 0 && d <= 232) ? static_cast<int>(d) : fallback;
}

namespace {

// Processes one domain can hold on one host (64 agents, their trainer, the simulator and tools).
constexpr uint32_t kLoopbackParticipantSlots = 96;

fdds::DomainParticipantQos LoopbackQos(const std::string& name) {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  const char* only = std::getenv("PLUGTHERM_DDS_TRANSPORT");
  // UDP by default. A process restarted after kill -9 takes over its dead predecessor's
  // participant id and so its shared-memory port; Fast DDS 2.9's surviving writers keep filling
  // the old port segment until their watchdog (healthy_check_timeout_ms) finds its listener dead.
  // Over shared memory alone the restarted agent's first answer came after a median 4.5 s
  // (47 kills; once 102 s, a missed step) against 0.5 s over UDP (tests/integration/repeated_kill.sh
  // with shm_only.xml). PLUGTHERM_DDS_TRANSPORT=shm+udp adds shared memory.
  const std::string transport = only ? only : "udp";
  if (transport != "udp") qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  // Bursts of many zones overflow small socket buffers (the kernel caps these at rmem_max).
  udp->receiveBufferSize = 4 * 1024 * 1024;
  udp->sendBufferSize = 4 * 1024 * 1024;
  // Discovery by unicast to every participant slot on this host (a locator without a port stands
  // for slots 0 .. maxInitialPeersRange - 1). Fast DDS's default covers 4 slots and loopback has
  // no multicast flag: a dashboard started beside a 3-zone run then saw every zone within 2.5 s
  // in 3 of 8 tries; with all slots covered, in 8 of 8.
  udp->maxInitialPeersRange = kLoopbackParticipantSlots;
  qos.transport().user_transports.push_back(udp);
  eprosima::fastrtps::rtps::Locator_t localhost;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(localhost, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(localhost);
  return qos;
}

}  // namespace

Result<std::unique_ptr<Node>> Node::Create(const NodeOptions& options) {
  if (options.domain_id < 0 || options.domain_id > 232)
    return Status::InvalidArgument(fmt::format("dds: domain id {} outside 0..232", options.domain_id));
  // Content filters read fields through the types' TypeObjects, on the reader's side and on the
  // writers' (which filter before sending), so every process registers them.
  static std::once_flag registered;
  std::call_once(registered, [] { registerplugthermTypes(); });
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  std::string profile = options.profile_file;
  if (profile.empty()) {
    const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
    if (env != nullptr) profile = env;
  }
  fdds::DomainParticipantQos qos;
  if (!profile.empty()) {
    // A profile only takes effect through the factory's default participant QoS, and Fast DDS 2.9
    // rebuilds that from the loaded files' is_default_profile participant only on a reset after
    // load_profiles (loading a file alone left the built-in transports on: every profile was
    // ignored). The environment's file first, so that an explicit one wins.
    factory->load_profiles();
    if (factory->load_XML_profiles_file(profile) != ReturnCode_t::RETCODE_OK)
      return Status::InvalidArgument(fmt::format("dds: cannot load XML profile {}", profile));
    factory->set_default_participant_qos(fdds::PARTICIPANT_QOS_DEFAULT);
    factory->get_default_participant_qos(qos);
    qos.name(options.name);
  } else {
    qos = LoopbackQos(options.name);
  }
  std::unique_ptr<Node> node(new Node());
  node->participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(options.domain_id), qos);
  if (node->participant_ == nullptr)
    return Status::Internal(fmt::format("dds: cannot create a participant on domain {}", options.domain_id));
  node->publisher_ = node->participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (node->publisher_ == nullptr) return Status::Internal("dds: cannot create a publisher");
  node->subscriber_ = node->participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (node->subscriber_ == nullptr) return Status::Internal("dds: cannot create a subscriber");
  return node;
}

Node::~Node() {
  if (participant_ == nullptr) return;
  // Readers and writers, then publisher/subscriber and topics, then the participant.
  if (publisher_ != nullptr) publisher_->delete_contained_entities();
  if (subscriber_ != nullptr) subscriber_->delete_contained_entities();
  if (publisher_ != nullptr) participant_->delete_publisher(publisher_);
  if (subscriber_ != nullptr) participant_->delete_subscriber(subscriber_);
  for (auto it = filters_.rbegin(); it != filters_.rend(); ++it) participant_->delete_contentfilteredtopic(*it);
  for (auto it = topics_.rbegin(); it != topics_.rend(); ++it) participant_->delete_topic(*it);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Result<fdds::ContentFilteredTopic*> Node::FilterFor(fdds::Topic* topic, const std::string& zone_id) {
  if (Status s = ValidateZoneId(zone_id); !s.ok()) return Status::InvalidArgument("dds: " + s.message());
  const std::string name = topic->get_name() + "/" + zone_id;
  fdds::ContentFilteredTopic* f = participant_->create_contentfilteredtopic(name, topic, "zone_id = %0", {"'" + zone_id + "'"});
  if (f == nullptr) return Status::Internal("dds: cannot create the filtered topic " + name);
  filters_.push_back(f);
  return f;
}

Result<fdds::Topic*> Node::TopicFor(const std::string& name, fdds::TopicDataType* type) {
  fdds::TypeSupport support(type);
  for (fdds::Topic* t : topics_)
    if (t->get_name() == name) return t;
  if (participant_->find_type(support.get_type_name()) == nullptr &&
      support.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    return Status::Internal("dds: cannot register type " + support.get_type_name());
  fdds::Topic* topic = participant_->create_topic(name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return Status::Internal("dds: cannot create topic " + name);
  topics_.push_back(topic);
  return topic;
}

}  // namespace plugtherm::dds
