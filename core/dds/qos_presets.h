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

// How soon a reliable writer repairs a lost sample (its heartbeat) and the lease its automatic
// liveliness offers, per kind of link. The LAN's heartbeat stays at 100 ms until it is measured on
// a Pi on Wi-Fi: 250 ms made lan.lan.delay-partition-beyond-lease miss its resync once. Measured
// with Fast DDS 2.9: a writer whose process is frozen or killed
// is reported not alive when its participant's discovery lease ends (20 s on loopback, the
// profile's leaseDuration on a LAN), not sooner at the writer's own lease.
struct LinkTiming {
  int heartbeat_ms;
  int liveliness_lease_ms;
};
inline constexpr LinkTiming kLoopbackTiming{100, 3000};  // the built-in loopback participant
inline constexpr LinkTiming kLanTiming{100, 10000};      // a participant from an XML profile (deploy/dds)

}  // namespace plugtherm::dds
