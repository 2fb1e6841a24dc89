// Who chose a step's set-point: reported in the CSV, Setpoint, AgentStatus and the book, so
// that the network's share of the decisions can be seen.
#pragma once

#include <cstdint>

namespace plugtherm::control {

// Wire value = enumerator value (Setpoint.source, AgentStatus.source, the book's source
// column). kPolicy is a baseline's own fixed policy (a fixed set-point, the schedule, the
// oracle); the learning controllers report the finer sources from kGuard on.
enum class SetpointSource : uint8_t {
  kPolicy = 0,
  kExploration = 1,
  kFailsafe = 2,        // nfq-paper: the step after a terminal cost
  kHold = 3,            // a reading was refused; the last set-point stays
  kUnoccupied = 4,
  kManual = 5,
  kGuard = 6,           // |PMV| past the comfort limit: one step toward comfort
  kRule = 7,            // the rule (the prior), alone while the book is young or as configured
  kKeep = 8,            // between decisions
  kNetwork = 9,         // the network departed from the rule's move
  kNetworkKeptRule = 10,  // the network was asked and kept the rule's move
  kModel = 11,          // the rule on the PMV its learnt response model predicts
  kWarmUp = 12,         // before occupancy, heating (cooling) toward it (precondition_hours)
};
// The highest value: what a received source is checked against. A warm-up step records no
// transition, so the book's sources end at kModel.
inline constexpr SetpointSource kLastSetpointSource = SetpointSource::kWarmUp;
const char* ToString(SetpointSource s);
// Sources in which the network chose the move (the network's share).
inline bool IsNetworkSource(SetpointSource s) {
  return s == SetpointSource::kNetwork || s == SetpointSource::kNetworkKeptRule;
}

}  // namespace plugtherm::control
