// Named QoS presets, one per kind of traffic, in ROS 2's vocabulary (DESIGN.md section 2).
// Every preset sets resource limits without an instance cap, so one topic carries hundreds of
// zones (Fast DDS's default of 10 instances would make the 11th zone's writes fail).
#pragma once

namespace plugtherm::dds {

enum class QosPreset {
  kLatestState,   // ZoneState: reliable, volatile, keep last 1 per zone
  kCommand,       // Setpoint: reliable, volatile, keep last 1 (a stale command must not replay)
  kTrainingData,  // Transition: reliable, volatile, keep all (bounded per zone)
  kRequest,       // TrainRequest, TrainRefusal: reliable, volatile, keep last 1 per zone
  kLatched,       // ModelUpdate, AgentStatus, BookWatermark: reliable, transient local, keep last 1
};

const char* ToString(QosPreset p);

}  // namespace plugtherm::dds
