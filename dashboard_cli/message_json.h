// Every plugtherm topic's sample as JSON (one object per sample, the IDL's field names), for
// `plugtherm-dash echo --json`, CSV rows and the readable default.
#pragma once

#include <nlohmann/json.hpp>

#include "core/dds/topics.h"

namespace plugtherm::dash {

nlohmann::json ToJson(const msg::ZoneState& m);
nlohmann::json ToJson(const msg::Setpoint& m);
nlohmann::json ToJson(const msg::Transition& m);
nlohmann::json ToJson(const msg::TrainRequest& m);
nlohmann::json ToJson(const msg::TrainRefusal& m);
nlohmann::json ToJson(const msg::ModelUpdate& m);
nlohmann::json ToJson(const msg::AgentStatus& m);
nlohmann::json ToJson(const msg::BookWatermark& m);

// "policy", "exploration", "failsafe", "hold", "unoccupied".
const char* SourceName(uint8_t source);

}  // namespace plugtherm::dash
