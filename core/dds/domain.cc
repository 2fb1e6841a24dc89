#include "core/dds/domain.h"

#include <cstdlib>

namespace plugtherm::dds {

int DomainFromEnvironment(int fallback) {
  const char* v = std::getenv("PLUGTHERM_DOMAIN_ID");
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long d = std::strtol(v, &end, 10);
  if (*end != '\0' || !ValidateDomainId(d).ok()) return fallback;
  return static_cast<int>(d);
}

}  // namespace plugtherm::dds
