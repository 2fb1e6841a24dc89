// plugtherm's topics: names and the generated types behind them (idl/plugtherm.idl).
#pragma once

#include "plugtherm.h"
#include "plugthermPubSubTypes.h"

namespace plugtherm::dds {

inline constexpr const char* kZoneStateTopic = "plugtherm/zone_state";
inline constexpr const char* kSetpointTopic = "plugtherm/setpoint";
inline constexpr const char* kTransitionTopic = "plugtherm/transition";
inline constexpr const char* kTrainRequestTopic = "plugtherm/train_request";
inline constexpr const char* kTrainRefusalTopic = "plugtherm/train_refusal";
inline constexpr const char* kModelUpdateTopic = "plugtherm/model_update";
inline constexpr const char* kAgentStatusTopic = "plugtherm/agent_status";
inline constexpr const char* kBookWatermarkTopic = "plugtherm/book_watermark";

}  // namespace plugtherm::dds
