// DDS domain ids: the one range rule for every entry path (flag, TOML, environment, Node::Create).
#pragma once

#include <cstdint>
#include <string>

#include "core/util/range_check.h"
#include "core/util/status.h"

namespace plugtherm::dds {

// The highest id whose RTPS ports fit in 16 bits with the default port mapping
// (7400 + 250 * domain + 11 + 2 * participant; RTPS 2.2 section 9.6.1.1, Fast DDS
// documentation "Domain ID": 0..232).
inline constexpr int kMaxDomainId = 232;

// "domain_id" in 0..kMaxDomainId, as a row for a config's CheckRanges table.
inline Range DomainIdRange(int64_t domain_id) { return {"domain_id", static_cast<double>(domain_id), 0, kMaxDomainId}; }

// The rule alone: "<where>: domain_id = <id> outside 0..232", else Ok.
inline Status ValidateDomainId(int64_t domain_id, const std::string& where = "dds") {
  return CheckRanges({DomainIdRange(domain_id)}, where);
}

// Domain id from PLUGTHERM_DOMAIN_ID when it is set to a valid id, else fallback.
int DomainFromEnvironment(int fallback);

}  // namespace plugtherm::dds
