#include "dashboard_cli/topic_tap.h"

#include <fmt/format.h>

#include "core/dds/topics.h"
#include "dashboard_cli/message_json.h"

namespace plugtherm::dash {
namespace {

template <typename T, typename PubSub>
Result<std::function<std::vector<nlohmann::json>(std::chrono::milliseconds)>> Make(dds::Node& node, const TopicInfo& t,
                                                                                   const std::string& zone) {
  auto reader = zone.empty() ? node.MakeReader<T, PubSub>(t.dds_topic, t.qos) : node.MakeZoneReader<T, PubSub>(t.dds_topic, t.qos, zone);
  if (!reader.ok()) return reader.status();
  auto r = std::make_shared<dds::Reader<T>>(*reader);
  return std::function<std::vector<nlohmann::json>(std::chrono::milliseconds)>([r](std::chrono::milliseconds timeout) {
    std::vector<nlohmann::json> out;
    r->Wait(timeout);
    T sample;
    while (r->Take(sample)) out.push_back(ToJson(sample));
    return out;
  });
}

}  // namespace

const std::vector<TopicInfo>& Topics() {
  static const std::vector<TopicInfo> topics = {
      {"zone_state", dds::kZoneStateTopic, "plugtherm::msg::ZoneState", dds::QosPreset::kLatestState},
      {"setpoint", dds::kSetpointTopic, "plugtherm::msg::Setpoint", dds::QosPreset::kCommand},
      {"transition", dds::kTransitionTopic, "plugtherm::msg::Transition", dds::QosPreset::kTrainingData},
      {"train_request", dds::kTrainRequestTopic, "plugtherm::msg::TrainRequest", dds::QosPreset::kRequest},
      {"train_refusal", dds::kTrainRefusalTopic, "plugtherm::msg::TrainRefusal", dds::QosPreset::kRequest},
      {"model_update", dds::kModelUpdateTopic, "plugtherm::msg::ModelUpdate", dds::QosPreset::kLatched},
      {"agent_status", dds::kAgentStatusTopic, "plugtherm::msg::AgentStatus", dds::QosPreset::kLatched},
      {"book_watermark", dds::kBookWatermarkTopic, "plugtherm::msg::BookWatermark", dds::QosPreset::kLatched},
  };
  return topics;
}

Result<TopicInfo> FindTopic(const std::string& name) {
  std::string names;
  for (const TopicInfo& t : Topics()) {
    if (t.name == name || t.dds_topic == name) return t;
    names += (names.empty() ? "" : ", ") + t.name;
  }
  return Status::InvalidArgument(fmt::format("unknown topic '{}' (one of: {})", name, names));
}

Result<std::unique_ptr<TopicTap>> TopicTap::Open(dds::Node& node, const TopicInfo& t, const std::string& zone) {
  Result<std::function<std::vector<nlohmann::json>(std::chrono::milliseconds)>> poll = Status::Internal("topic");
  if (t.name == "zone_state") poll = Make<msg::ZoneState, msg::ZoneStatePubSubType>(node, t, zone);
  else if (t.name == "setpoint") poll = Make<msg::Setpoint, msg::SetpointPubSubType>(node, t, zone);
  else if (t.name == "transition") poll = Make<msg::Transition, msg::TransitionPubSubType>(node, t, zone);
  else if (t.name == "train_request") poll = Make<msg::TrainRequest, msg::TrainRequestPubSubType>(node, t, zone);
  else if (t.name == "train_refusal") poll = Make<msg::TrainRefusal, msg::TrainRefusalPubSubType>(node, t, zone);
  else if (t.name == "model_update") poll = Make<msg::ModelUpdate, msg::ModelUpdatePubSubType>(node, t, zone);
  else if (t.name == "agent_status") poll = Make<msg::AgentStatus, msg::AgentStatusPubSubType>(node, t, zone);
  else if (t.name == "book_watermark") poll = Make<msg::BookWatermark, msg::BookWatermarkPubSubType>(node, t, zone);
  if (!poll.ok()) return poll.status();
  std::unique_ptr<TopicTap> tap(new TopicTap());
  tap->poll_ = std::move(poll).value();
  return tap;
}

std::vector<nlohmann::json> TopicTap::Poll(std::chrono::milliseconds timeout) { return poll_(timeout); }

}  // namespace plugtherm::dash
