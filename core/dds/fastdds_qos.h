// The Fast DDS QoS of each preset (qos_presets.h). Inside core/dds only: callers name presets
// through the topic table (topics.h), never Fast DDS types.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "core/dds/qos_presets.h"

namespace plugtherm::dds {

eprosima::fastdds::dds::DataWriterQos WriterQos(QosPreset p);
eprosima::fastdds::dds::DataReaderQos ReaderQos(QosPreset p);

}  // namespace plugtherm::dds
