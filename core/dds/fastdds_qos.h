// The Fast DDS QoS of each preset (qos_presets.h). Inside core/dds only: callers name presets
// through the topic table (topics.h), never Fast DDS types.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "core/dds/qos_presets.h"

namespace plugtherm::dds {

// `deadline_ms` > 0: a kCommand writer offers, and a kCommand reader requests, a sample of each
// zone at least that often (DDS DEADLINE); other presets and 0 have none.
eprosima::fastdds::dds::DataWriterQos WriterQos(QosPreset p, const LinkTiming& timing, int64_t deadline_ms = 0);
// `watch`: request the longest LinkTiming lease, so the reader is told when a writer's process
// stops asserting its liveliness (Fast DDS tracks liveliness only for a finite requested lease).
eprosima::fastdds::dds::DataReaderQos ReaderQos(QosPreset p, bool watch = false, int64_t deadline_ms = 0);

}  // namespace plugtherm::dds
