#include "core/control/features.h"

namespace plugtherm::control {

int FeatureCount(const FeatureConfig& config) {
  return learning::kStateSize + (config.setpoint ? 1 : 0) + (config.hour_of_day ? 1 : 0);
}

learning::FeatureVector MakeFeatures(const FeatureConfig& config, const learning::StateVector& sensors,
                                     double setpoint_c, LocalSeconds t) {
  learning::FeatureVector f = learning::SensorFeatures(sensors);
  size_t next = learning::kStateSize;
  if (config.setpoint) f[next++] = static_cast<float>(setpoint_c);
  if (config.hour_of_day) {
    const int64_t s = ((t % 86400) + 86400) % 86400;
    f[next++] = static_cast<float>(static_cast<double>(s) / 3600.0);
  }
  return f;
}

}  // namespace plugtherm::control
