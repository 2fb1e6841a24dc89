// One sensor reading's origin, read only from the agent's loop. A source gives its latest
// value with the wall time it was measured or received, or why it has none; it never blocks
// for long and never throws. Staleness and plausibility are judged by ReadingSet, not here.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/util/status.h"
#include "edge_agent/sources/source_config.h"

namespace plugtherm::edge {

struct Sample {
  double value = 0;
  int64_t at_s = 0;  // wall seconds
};

class ReadingSource {
 public:
  virtual ~ReadingSource() = default;
  virtual Result<Sample> Latest(int64_t now_s) = 0;
  // An MQTT message on some topic; a source not listening to it ignores it (Ok). A bad
  // payload on its topic is an error naming the topic; the last good sample is kept.
  virtual Status Offer(const std::string& topic, const std::string& payload, int64_t now_s) = 0;
  virtual std::string topic() const { return {}; }
  // For messages: "iio /sys/bus/iio/devices/iio:device0/in_temp_input".
  virtual std::string Describe() const = 0;
};

// The source a config entry names (its values were checked when the config was read).
std::unique_ptr<ReadingSource> MakeSource(const ReadingSourceConfig& config);

// A Linux IIO channel file: a decimal number in milli-units (in_temp_input in milli-degrees C,
// in_humidityrelative_input in milli-percent, the kernel's ABI for BME280, SHT3x, HTU21 ...).
// Read afresh at every Latest: the driver measures on each read.
std::string IioChannelFile(control::Reading reading);

// The value at `field` ("a.b.c") of a JSON payload, or the whole payload when `field` is empty;
// a payload that is not JSON is the string it holds ("heat", "ON"). Errors name the field.
Result<nlohmann::json> ValueAtField(const std::string& payload, const std::string& field);

// The number at `field` (ValueAtField), or the payload itself when `field` is empty (a bare
// number, as Home Assistant state topics publish). Errors name what was wrong.
Result<double> NumberAtField(const std::string& payload, const std::string& field);

}  // namespace plugtherm::edge
