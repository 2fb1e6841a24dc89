// Named QoS presets, one per kind of traffic, in ROS 2's vocabulary (DESIGN.md section 2).
// Every preset sets resource limits without an instance cap, so one topic carries hundreds of
// zones (Fast DDS's default of 10 instances would make the 11th zone's writes fail).
#pragma once

#include <string>

#include "core/util/status.h"

namespace plugtherm::dds {

enum class QosPreset {
  kLatestState,   // ZoneState, BookWatermark: reliable, volatile, keep last 1 per zone
  kCommand,       // Setpoint: reliable, volatile, keep last 1 (a stale command must not replay),
                  // with the node's command deadline (NodeOptions::command_deadline_ms)
  kTrainingData,  // Transition: reliable, volatile, keep all (bounded per zone)
  kRequest,       // TrainRequest, TrainRefusal: reliable, volatile, keep last 1 per zone
  kLatched,       // ModelUpdate, AgentStatus: reliable, transient local, keep last 1
};

const char* ToString(QosPreset p);

// How soon a reliable writer repairs a lost sample (its heartbeat, sent while a sample is
// unacknowledged), the lease its automatic liveliness offers and, where set, its participant's
// discovery lease, per kind of link, by name (NodeOptions::link). The LAN's heartbeat stays at
// 100 ms: 250 ms made lan.lan.delay-partition-beyond-lease miss its resync once. A Pi on Wi-Fi
// repairs at 500 ms (a step is 10 minutes) and its participant holds a 30 s lease instead of the
// profile's, so a power-saving radio's pause is not a death: measured with Fast DDS 2.9, a
// writer whose process is frozen or killed is reported not alive when its participant's
// discovery lease ends (20 s on loopback, the profile's leaseDuration on a LAN), not sooner at
// the writer's own lease.
struct LinkTiming {
  const char* name;
  int heartbeat_ms;
  int liveliness_lease_ms;
  int participant_lease_ms;  // 0: the profile's (Fast DDS's 20 s without one)
};
inline constexpr LinkTiming kLoopbackTiming{"loopback", 100, 3000, 0};  // the built-in loopback participant
inline constexpr LinkTiming kLanTiming{"lan", 100, 10000, 0};           // the default with an XML profile (deploy/dds)
inline constexpr LinkTiming kWifiTiming{"wifi", 500, 20000, 30000};
inline constexpr LinkTiming kLinkTimings[] = {kLoopbackTiming, kLanTiming, kWifiTiming};

// The preset named `name`; else an error naming `what` and the names.
Result<LinkTiming> LinkTimingNamed(const std::string& name, const std::string& what);

}  // namespace plugtherm::dds
