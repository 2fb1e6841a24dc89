// Inside core/dds only: the fastddsgen type support of each message type of topics.h, and the
// one place where a type is registered with a participant.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <string>

#include "core/dds/topics.h"
#include "core/util/status.h"
#include "plugthermPubSubTypes.h"

namespace plugtherm::dds::detail {

template <typename T>
struct TypeSupportOf;

#define PLUGTHERM_TYPE_SUPPORT(M)                                                    \
  template <>                                                                        \
  struct TypeSupportOf<msg::M> {                                                     \
    using Type = msg::M##PubSubType;                                                 \
    static_assert(TopicTraits<msg::M>::kName.size() > 0, "every type has a topic"); \
  }
PLUGTHERM_TYPE_SUPPORT(ZoneState);
PLUGTHERM_TYPE_SUPPORT(Setpoint);
PLUGTHERM_TYPE_SUPPORT(Transition);
PLUGTHERM_TYPE_SUPPORT(TrainRequest);
PLUGTHERM_TYPE_SUPPORT(TrainRefusal);
PLUGTHERM_TYPE_SUPPORT(ModelUpdate);
PLUGTHERM_TYPE_SUPPORT(AgentStatus);
PLUGTHERM_TYPE_SUPPORT(BookWatermark);
#undef PLUGTHERM_TYPE_SUPPORT

// Registers `type` (taking it) with the participant unless a type of its name already is, and
// returns the registered name.
Result<std::string> RegisterType(eprosima::fastdds::dds::DomainParticipant* participant,
                                 eprosima::fastdds::dds::TopicDataType* type);

}  // namespace plugtherm::dds::detail
