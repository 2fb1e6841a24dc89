// Messages as the CDR bytes that carry them on the wire, for tests and fuzzing (receivers get
// samples from Reader<T>). T is one of dds::Messages.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/dds/topics.h"

namespace plugtherm::dds {

// Decodes `size` bytes (the encapsulation header first) into `out`; false when they do not
// decode, as Fast DDS's reader then drops the sample.
template <typename T>
bool FromCdr(const uint8_t* data, size_t size, T& out);

}  // namespace plugtherm::dds
