// Between the wire types of idl/plugtherm.idl and core's own types, and the rule each message
// must pass as received. A sample that fails its rule is refused by the receiver (logged and
// counted, never acted on); the rules are the ones the same values meet on their other entry
// paths (zone ids: util/zone_id.h; set-points: control/rules.h; tradeoff: the controller's).
#pragma once

#include "core/control/decision_cycle.h"
#include "core/control/retrainer.h"
#include "core/control/transition.h"
#include "core/dds/topics.h"
#include "core/storage/model_registry.h"

namespace plugtherm::dds {

msg::Transition ToMessage(const control::Transition& t);
// Refuses a bad zone id, an action outside 0..2, a non-positive sequence number, a time out of
// range or a non-finite quantity.
Result<control::Transition> FromMessage(const msg::Transition& m);

// The command answering ZoneState `step` of the zone with decision `d`.
msg::Setpoint ToSetpoint(const std::string& zone_id, int64_t step, const control::Decision& d);

// A model as the update that carries it; request_id is the request it answers (0: none).
msg::ModelUpdate ToMessage(const storage::StoredModel& m, uint64_t request_id);

// A retrain request as the agent sends it, with its learning configuration digest.
msg::TrainRequest ToMessage(const control::RetrainRequest& r, uint64_t config_digest);
// The request the trainer serves: the base model decoded for `network` (its error as
// learning::DecodeQModel gives it). The message has passed CheckReceived.
Result<control::RetrainRequest> FromMessage(const msg::TrainRequest& m, const learning::MlpShape& network);

// ZoneState.hvac_running: what the device did since the previous state (Observation::cooling).
inline constexpr uint8_t kHvacIdle = 0;  // or not reported
inline constexpr uint8_t kHvacHeating = 1;
inline constexpr uint8_t kHvacCooling = 2;

control::Observation ToObservation(const msg::ZoneState& s);
// The readings of `o` on `s`, with its device's direction (zone, step and time are left as they are).
void SetReadings(const control::Observation& o, msg::ZoneState& s);

// Zone id, step >= 0, time in range and hvac_running one of kHvac*. The readings themselves are judged by the decision
// cycle (DecisionCycle::Validate), which holds a safe set-point and counts each bad one.
Status CheckReceived(const msg::ZoneState& m);
// Zone id, step >= 0, set-point finite within kSetpointLowestC..kSetpointHighestC, known source.
Status CheckReceived(const msg::Setpoint& m);
// Zone id, 1 <= up_to_seq, tradeoff 0..1, base model no larger than the codec allows.
Status CheckReceived(const msg::TrainRequest& m);
// Zone id and trained_up_to_seq >= 0 (the model bytes are judged by learning::DecodeQModel).
Status CheckReceived(const msg::ModelUpdate& m);
Status CheckReceived(const msg::BookWatermark& m);
Status CheckReceived(const msg::TrainRefusal& m);
Status CheckReceived(const msg::AgentStatus& m);

}  // namespace plugtherm::dds
