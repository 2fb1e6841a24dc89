#include "core/dds/dds_node.h"

#include <cstdlib>
#include <fmt/format.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <sstream>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "core/dds/fastdds_qos.h"
#include "core/dds/fastdds_security.h"
#include "core/dds/type_support.h"
#include "core/util/zone_id.h"
#include "plugthermTypeObject.h"

namespace plugtherm::dds {
namespace fdds = eprosima::fastdds::dds;

namespace detail {

struct WriterEntity {
  fdds::DataWriter* writer;
};
std::string GuidText(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream text;
  text << guid;
  return text.str();
}

// What a watch reader learns of its writers: whose liveliness it has seen asserted and not lost
// (by GUID), and which zones' samples are overdue (its requested deadline passed without one).
// Fast DDS names the overdue instance by handle; Take tells which zone a handle is.
class WriterWatch final : public fdds::DataReaderListener {
 public:
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) override {
    const std::string guid = GuidText(eprosima::fastrtps::rtps::iHandle2GUID(s.last_publication_handle));
    std::lock_guard<std::mutex> lock(mu_);
    if (s.alive_count_change > 0) alive_.insert(guid);
    if (s.alive_count_change < 0 || s.not_alive_count_change > 0) alive_.erase(guid);
  }
  void on_requested_deadline_missed(fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus& s) override {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = zone_of_.find(s.last_instance_handle);
    if (it != zone_of_.end()) late_.insert(it->second);
  }
  void Heard(const fdds::InstanceHandle_t& instance, const std::string& zone) {
    std::lock_guard<std::mutex> lock(mu_);
    zone_of_[instance] = zone;
    late_.erase(zone);
  }
  bool Alive(const std::string& guid) const {
    std::lock_guard<std::mutex> lock(mu_);
    return alive_.count(guid) > 0;
  }
  bool Late(const std::string& zone) const {
    std::lock_guard<std::mutex> lock(mu_);
    return late_.count(zone) > 0;
  }

 private:
  mutable std::mutex mu_;
  std::set<std::string> alive_;
  std::map<fdds::InstanceHandle_t, std::string> zone_of_;
  std::set<std::string> late_;
};

// The participant's listener, always on: the writers' scopes (used with security on only) and
// the other participants' names, by GUID, from discovery (Node::PeerNames). Fast DDS reports a
// peer removed when it leaves and dropped when its discovery lease ends without a word.
class ParticipantEvents final : public WriterScopes {
 public:
  void on_participant_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
    std::lock_guard<std::mutex> lock(mu_);
    if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT)
      names_.erase(info.info.m_guid);
    else
      names_[info.info.m_guid] = info.info.m_participantName.to_string();
  }
  std::vector<std::string> Names(const std::string& prefix) const {
    std::set<std::string> found;
    std::lock_guard<std::mutex> lock(mu_);
    for (const auto& [guid, name] : names_)
      if (name.compare(0, prefix.size(), prefix) == 0) found.insert(name);
    return {found.begin(), found.end()};
  }

 private:
  mutable std::mutex mu_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::string> names_;
};

struct ReaderEntity {
  fdds::DataReader* reader;
  const WriterScopes* scopes;  // null with security off
  // A watch reader's only (MakeWatchReader); outlives the reader: ~Node::Impl deletes readers first.
  std::unique_ptr<WriterWatch> watch;
};

// Content filters read fields through the types' TypeObjects, on the reader's side and on the
// writers' (which filter before sending), so every process registers them, once, before its first
// participant exists: Fast DDS 2.9's discovery threads build dynamic types from the TypeObjects
// peers announce in the same TypeObjectFactory, and filling it while they read crashed the
// trainer at start (SIGSEGV in DynamicType::get_all_members, 1 run in about 20).
void RegisterTypeObjects() {
  static std::once_flag type_objects;
  std::call_once(type_objects, [] { registerplugthermTypes(); });
}

Result<std::string> RegisterType(fdds::DomainParticipant* participant, fdds::TopicDataType* type) {
  fdds::TypeSupport support(type);
  // Other vendors: Fast DDS 2.9 announces TYPE_INFORMATION (pid 0x75) in a form XTypes 1.3 does
  // not define, and Cyclone DDS 0.10 drops every endpoint that carries it (cyclonedds issue 1583),
  // so no sample would flow. Without it, endpoints match by type name; content filters still read
  // fields through the registered TypeObjects. Checked by tests/interop (docs/interop.md).
  support->auto_fill_type_information(false);
  if (participant->find_type(support.get_type_name()) == nullptr &&
      support.register_type(participant) != ReturnCode_t::RETCODE_OK)
    return Status::Internal("dds: cannot register type " + support.get_type_name());
  return support.get_type_name();
}

}  // namespace detail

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

// The XML profile the node's participant comes from: the option's, else the environment's; empty
// for the loopback default.
std::string ProfileOf(const NodeOptions& options) {
  if (!options.profile_file.empty()) return options.profile_file;
  const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  return env != nullptr ? env : "";
}

// The participant's QoS: from the XML profile when one is named, else the loopback default.
Result<fdds::DomainParticipantQos> ParticipantQos(const NodeOptions& options) {
  const std::string profile = ProfileOf(options);
  if (profile.empty()) return LoopbackQos(options.name);
  // A profile only takes effect through the factory's default participant QoS, and Fast DDS 2.9
  // rebuilds that from the loaded files' is_default_profile participant only on a reset after
  // load_profiles (loading a file alone left the built-in transports on: every profile was
  // ignored). The environment's file first, so that an explicit one wins.
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  factory->load_profiles();
  if (factory->load_XML_profiles_file(profile) != ReturnCode_t::RETCODE_OK)
    return Status::InvalidArgument(fmt::format("dds: cannot load XML profile {}", profile));
  factory->set_default_participant_qos(fdds::PARTICIPANT_QOS_DEFAULT);
  fdds::DomainParticipantQos qos;
  factory->get_default_participant_qos(qos);
  qos.name(options.name);
  return qos;
}

template <typename T>
fdds::TopicDataType* NewTypeSupport() {
  return new typename detail::TypeSupportOf<T>::Type();
}

}  // namespace

struct Node::Impl {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  std::vector<fdds::Topic*> topics;
  std::vector<fdds::ContentFilteredTopic*> filters;
  std::vector<std::unique_ptr<detail::WriterEntity>> writers;
  std::vector<std::unique_ptr<detail::ReaderEntity>> readers;
  LinkTiming timing = kLoopbackTiming;
  int64_t command_deadline_ms = 0;
  // The participant's listener (~Impl deletes the participant first); readers consult its
  // writer scopes with security on only.
  std::unique_ptr<detail::ParticipantEvents> events;
  bool secure = false;

  ~Impl();
  Result<fdds::Topic*> TopicFor(const std::string& name, fdds::TopicDataType* type);
  Result<fdds::ContentFilteredTopic*> FilterFor(fdds::Topic* topic, const std::string& zone_id);
  // Takes `type`. A reader with a zone_id reads that zone only, else every zone.
  Result<detail::WriterEntity*> NewWriter(const std::string& topic, fdds::TopicDataType* type, QosPreset preset);
  Result<detail::ReaderEntity*> NewReader(const std::string& topic, fdds::TopicDataType* type, QosPreset preset,
                                          const std::string* zone_id, bool watch = false);
};

Node::Node(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Node::~Node() = default;

Result<std::unique_ptr<Node>> Node::Create(const NodeOptions& options) {
  if (Status s = ValidateDomainId(options.domain_id); !s.ok()) return s;
  if (options.command_deadline_ms < 0 || options.command_deadline_ms > kMaxCommandDeadlineMs)
    return Status::InvalidArgument(fmt::format("dds: command_deadline_ms {} is outside 0..{}", options.command_deadline_ms, kMaxCommandDeadlineMs));
  auto profile_qos = ParticipantQos(options);
  if (!profile_qos.ok()) return profile_qos.status();
  fdds::DomainParticipantQos qos = *profile_qos;
  fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  detail::RegisterTypeObjects();
  auto impl = std::make_unique<Impl>();
  impl->timing = ProfileOf(options).empty() ? kLoopbackTiming : kLanTiming;
  if (!options.link.empty()) {
    auto timing = LinkTimingNamed(options.link, "dds: link");
    if (!timing.ok()) return timing.status();
    impl->timing = *timing;
  }
  if (impl->timing.participant_lease_ms > 0) {
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.leaseDuration = eprosima::fastrtps::Duration_t(impl->timing.participant_lease_ms / 1000, 0);
    discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(impl->timing.participant_lease_ms / 6000, 0);
  }
  impl->command_deadline_ms = options.command_deadline_ms;
  if (!options.security_dir.empty()) {
    Status s = ApplySecurity(options.security_dir, options.identity, options.write_partitions, options.read_partitions, qos, publisher_qos, subscriber_qos);
    if (!s.ok()) return s;
    impl->secure = true;
  }
  impl->events = std::make_unique<detail::ParticipantEvents>();
  impl->participant = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(options.domain_id), qos, impl->events.get(), fdds::StatusMask::none());
  if (impl->participant == nullptr)
    return Status::Internal(fmt::format("dds: cannot create a participant on domain {}", options.domain_id));
  impl->publisher = impl->participant->create_publisher(publisher_qos);
  if (impl->publisher == nullptr) return Status::Internal("dds: cannot create a publisher");
  impl->subscriber = impl->participant->create_subscriber(subscriber_qos);
  if (impl->subscriber == nullptr) return Status::Internal("dds: cannot create a subscriber");
  return std::unique_ptr<Node>(new Node(std::move(impl)));
}

Node::Impl::~Impl() {
  if (participant == nullptr) return;
  // Readers and writers, then publisher/subscriber and topics, then the participant.
  if (publisher != nullptr) publisher->delete_contained_entities();
  if (subscriber != nullptr) subscriber->delete_contained_entities();
  if (publisher != nullptr) participant->delete_publisher(publisher);
  if (subscriber != nullptr) participant->delete_subscriber(subscriber);
  for (auto it = filters.rbegin(); it != filters.rend(); ++it) participant->delete_contentfilteredtopic(*it);
  for (auto it = topics.rbegin(); it != topics.rend(); ++it) participant->delete_topic(*it);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

Result<fdds::ContentFilteredTopic*> Node::Impl::FilterFor(fdds::Topic* topic, const std::string& zone_id) {
  if (Status s = ValidateZoneId(zone_id); !s.ok()) return Status::InvalidArgument("dds: " + s.message());
  const std::string name = topic->get_name() + "/" + zone_id;
  const std::string expression = fmt::format("{} = %0", kZoneKey);
  fdds::ContentFilteredTopic* f = participant->create_contentfilteredtopic(name, topic, expression, {"'" + zone_id + "'"});
  if (f == nullptr) return Status::Internal("dds: cannot create the filtered topic " + name);
  filters.push_back(f);
  return f;
}

Result<fdds::Topic*> Node::Impl::TopicFor(const std::string& name, fdds::TopicDataType* type) {
  for (fdds::Topic* t : topics)
    if (t->get_name() == name) {
      delete type;
      return t;
    }
  auto type_name = detail::RegisterType(participant, type);
  if (!type_name.ok()) return type_name.status();
  fdds::Topic* topic = participant->create_topic(name, *type_name, fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) return Status::Internal("dds: cannot create topic " + name);
  topics.push_back(topic);
  return topic;
}

Result<detail::WriterEntity*> Node::Impl::NewWriter(const std::string& topic, fdds::TopicDataType* type, QosPreset preset) {
  auto t = TopicFor(topic, type);
  if (!t.ok()) return t.status();
  fdds::DataWriter* w = publisher->create_datawriter(*t, WriterQos(preset, timing, command_deadline_ms));
  if (w == nullptr) return Status::Internal("dds: cannot create a writer on " + topic);
  writers.push_back(std::make_unique<detail::WriterEntity>(detail::WriterEntity{w}));
  return writers.back().get();
}

Result<detail::ReaderEntity*> Node::Impl::NewReader(const std::string& topic, fdds::TopicDataType* type, QosPreset preset,
                                                    const std::string* zone_id, bool watch) {
  auto t = TopicFor(topic, type);
  if (!t.ok()) return t.status();
  fdds::TopicDescription* description = *t;
  if (zone_id != nullptr) {
    auto f = FilterFor(*t, *zone_id);
    if (!f.ok()) return f.status();
    description = *f;
  }
  // Only a watch reader listens: the agents' readers on the decision path get no callbacks.
  auto listener = watch ? std::make_unique<detail::WriterWatch>() : nullptr;
  const fdds::StatusMask mask = watch ? fdds::StatusMask::liveliness_changed() << fdds::StatusMask::requested_deadline_missed()
                                      : fdds::StatusMask::none();
  fdds::DataReader* r = subscriber->create_datareader(description, ReaderQos(preset, watch, command_deadline_ms), listener.get(), mask);
  if (r == nullptr) return Status::Internal("dds: cannot create a reader on " + description->get_name());
  readers.push_back(std::make_unique<detail::ReaderEntity>(detail::ReaderEntity{r, secure ? events.get() : nullptr, std::move(listener)}));
  return readers.back().get();
}

std::vector<std::string> Node::PeerNames(const std::string& prefix) const { return impl_->events->Names(prefix); }

template <typename T>
Result<Writer<T>> Node::MakeWriter() {
  auto w = impl_->NewWriter(std::string(TopicTraits<T>::kName), NewTypeSupport<T>(), TopicTraits<T>::kQos);
  if (!w.ok()) return w.status();
  return Writer<T>(*w);
}

template <typename T>
Result<Reader<T>> Node::MakeReader() {
  auto r = impl_->NewReader(std::string(TopicTraits<T>::kName), NewTypeSupport<T>(), TopicTraits<T>::kQos, nullptr);
  if (!r.ok()) return r.status();
  return Reader<T>(*r);
}

template <typename T>
Result<Reader<T>> Node::MakeWatchReader() {
  auto r = impl_->NewReader(std::string(TopicTraits<T>::kName), NewTypeSupport<T>(), TopicTraits<T>::kQos, nullptr, true);
  if (!r.ok()) return r.status();
  return Reader<T>(*r);
}

template <typename T>
Result<Reader<T>> Node::MakeZoneReader(const std::string& zone_id) {
  auto r = impl_->NewReader(std::string(TopicTraits<T>::kName), NewTypeSupport<T>(), TopicTraits<T>::kQos, &zone_id);
  if (!r.ok()) return r.status();
  return Reader<T>(*r);
}

template <typename T>
Status Writer<T>::Write(const T& sample) {
  T copy = sample;
  return entity_->writer->write(&copy) ? Status::Ok() : Status::IoError("dds: write failed");
}

template <typename T>
int Writer<T>::MatchedReaders() const {
  fdds::PublicationMatchedStatus s;
  entity_->writer->get_publication_matched_status(s);
  return s.current_count;
}

template <typename T>
bool Writer<T>::WaitForReaders(int n, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (MatchedReaders() < n) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

template <typename T>
bool Reader<T>::Take(T& out) {
  std::string writer;
  return Take(out, writer);
}

template <typename T>
bool Reader<T>::Take(T& out, std::string& writer) {
  fdds::SampleInfo info;
  const WriterScopes* scopes = entity_->scopes;
  while (entity_->reader->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (scopes != nullptr && !scopes->Allows(info.sample_identity.writer_guid(), out.zone_id())) continue;
    writer = detail::GuidText(info.sample_identity.writer_guid());
    if (entity_->watch != nullptr) entity_->watch->Heard(info.instance_handle, out.zone_id());
    return true;
  }
  return false;
}

template <typename T>
bool Reader<T>::Wait(std::chrono::milliseconds timeout) {
  return entity_->reader->wait_for_unread_message(
      eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) / 1000.0));
}

template <typename T>
bool Reader<T>::WriterAlive(const std::string& writer) const {
  return entity_->watch != nullptr && entity_->watch->Alive(writer);
}

template <typename T>
bool Reader<T>::Late(const std::string& zone) const {
  return entity_->watch != nullptr && entity_->watch->Late(zone);
}

template <typename T>
int Reader<T>::MatchedWriters() const {
  fdds::SubscriptionMatchedStatus s;
  entity_->reader->get_subscription_matched_status(s);
  return s.current_count;
}

// Every message type of topics.h (a type missing here fails to link where it is used).
#define PLUGTHERM_DDS_MESSAGE(M)                                           \
  template class Writer<msg::M>;                                           \
  template class Reader<msg::M>;                                           \
  template Result<Writer<msg::M>> Node::MakeWriter<msg::M>();              \
  template Result<Reader<msg::M>> Node::MakeReader<msg::M>();              \
  template Result<Reader<msg::M>> Node::MakeWatchReader<msg::M>();         \
  template Result<Reader<msg::M>> Node::MakeZoneReader<msg::M>(const std::string&)
PLUGTHERM_DDS_MESSAGE(ZoneState);
PLUGTHERM_DDS_MESSAGE(Setpoint);
PLUGTHERM_DDS_MESSAGE(Transition);
PLUGTHERM_DDS_MESSAGE(TrainRequest);
PLUGTHERM_DDS_MESSAGE(TrainRefusal);
PLUGTHERM_DDS_MESSAGE(ModelUpdate);
PLUGTHERM_DDS_MESSAGE(AgentStatus);
PLUGTHERM_DDS_MESSAGE(BookWatermark);
#undef PLUGTHERM_DDS_MESSAGE

}  // namespace plugtherm::dds
