#include "core/control/setpoint_source.h"

namespace plugtherm::control {

const char* ToString(SetpointSource s) {
  switch (s) {
    case SetpointSource::kPolicy: return "policy";
    case SetpointSource::kExploration: return "exploration";
    case SetpointSource::kFailsafe: return "failsafe";
    case SetpointSource::kHold: return "hold";
    case SetpointSource::kUnoccupied: return "unoccupied";
    case SetpointSource::kManual: return "manual";
    case SetpointSource::kGuard: return "guard";
    case SetpointSource::kRule: return "rule";
    case SetpointSource::kKeep: return "keep";
    case SetpointSource::kNetwork: return "network";
    case SetpointSource::kNetworkKeptRule: return "network-kept-rule";
    case SetpointSource::kModel: return "model";
    case SetpointSource::kWarmUp: return "warm-up";
  }
  return "unknown";
}

}  // namespace plugtherm::control
