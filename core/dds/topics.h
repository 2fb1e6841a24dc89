// plugtherm's topics: the one table that pairs each message type of idl/plugtherm.idl with its
// topic name, its registered type name and its QoS preset. Node::MakeWriter<T>() and the readers
// look the topic up here, so a caller cannot put a type on another type's topic or give one end
// of a topic other QoS than the other (which DDS would not report: the two ends just never match).
#pragma once

#include <string_view>
#include <tuple>
#include <type_traits>

#include "core/dds/qos_presets.h"
#include "plugtherm.h"

namespace plugtherm::dds {

// Every type is keyed by this field (idl/plugtherm.idl); zone readers filter on it.
inline constexpr const char* kZoneKey = "zone_id";

// Specialised below for each message type and for nothing else.
template <typename T>
struct TopicTraits;

#define PLUGTHERM_TOPIC(Type, topic, preset)                                                   \
  template <>                                                                                 \
  struct TopicTraits<msg::Type> {                                                             \
    static constexpr std::string_view kName = "plugtherm/" topic;                             \
    static constexpr std::string_view kShortName = topic;                                     \
    static constexpr std::string_view kType = "plugtherm::msg::" #Type; /* fastddsgen's name */ \
    static constexpr QosPreset kQos = preset;                                                 \
  }

PLUGTHERM_TOPIC(ZoneState, "zone_state", QosPreset::kLatestState);
PLUGTHERM_TOPIC(Setpoint, "setpoint", QosPreset::kCommand);
PLUGTHERM_TOPIC(Transition, "transition", QosPreset::kTrainingData);
PLUGTHERM_TOPIC(TrainRequest, "train_request", QosPreset::kRequest);
PLUGTHERM_TOPIC(TrainRefusal, "train_refusal", QosPreset::kRequest);
PLUGTHERM_TOPIC(ModelUpdate, "model_update", QosPreset::kLatched);
PLUGTHERM_TOPIC(AgentStatus, "agent_status", QosPreset::kLatched);
// Not latched: a reader matching a transient-local writer again (a trainer back after its lease)
// is sent a GAP for every sequence number that writer ever replaced, and Fast DDS 2.9 walks each
// one (StatefulReader::processGapMsg); 64 agents doing so stalled a 64-zone run from 1.4 steps a
// second to 0.1. The trainer repeats every served zone's watermark instead (kWatermarkRepeat).
PLUGTHERM_TOPIC(BookWatermark, "book_watermark", QosPreset::kLatestState);

#undef PLUGTHERM_TOPIC

// Every message type, in the order tools list them.
using Messages = std::tuple<msg::ZoneState, msg::Setpoint, msg::Transition, msg::TrainRequest, msg::TrainRefusal,
                            msg::ModelUpdate, msg::AgentStatus, msg::BookWatermark>;

// Calls f(std::type_identity<T>{}) for each message type T, in the order of Messages.
template <typename F>
void ForEachMessage(F&& f) {
  [&]<typename... T>(std::type_identity<std::tuple<T...>>) { (f(std::type_identity<T>{}), ...); }(
      std::type_identity<Messages>{});
}

}  // namespace plugtherm::dds
