#include "core/dds/cdr.h"

#include <cstring>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "core/dds/type_support.h"

namespace plugtherm::dds {

template <typename T>
bool FromCdr(const uint8_t* data, size_t size, T& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  typename detail::TypeSupportOf<T>::Type type;
  try {
    return type.deserialize(&payload, &out);
  } catch (...) {
    return false;  // Fast CDR throws on a short buffer
  }
}

#define PLUGTHERM_CDR_MESSAGE(M) template bool FromCdr<msg::M>(const uint8_t*, size_t, msg::M&)
PLUGTHERM_CDR_MESSAGE(ZoneState);
PLUGTHERM_CDR_MESSAGE(Setpoint);
PLUGTHERM_CDR_MESSAGE(Transition);
PLUGTHERM_CDR_MESSAGE(TrainRequest);
PLUGTHERM_CDR_MESSAGE(TrainRefusal);
PLUGTHERM_CDR_MESSAGE(ModelUpdate);
PLUGTHERM_CDR_MESSAGE(AgentStatus);
PLUGTHERM_CDR_MESSAGE(BookWatermark);
#undef PLUGTHERM_CDR_MESSAGE

}  // namespace plugtherm::dds
