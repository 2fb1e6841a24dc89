// DDS-Security (Fast DDS's builtin.PKI-DH, builtin.Access-Permissions, builtin.AES-GCM-GMAC) for
// one participant, from a security folder laid out by deploy/security/make-pki.sh:
//
//   DIR/ca.cert.pem         identity CA and permissions CA
//   DIR/governance.p7s      the domain's governance, signed by the CA
//   DIR/<identity>/cert.pem key.pem permissions.p7s
//   DIR/crl.pem             the identities the CA revoked (optional: only after a revocation)
//
// Identities are named by role: edge-<zone id>, trainer, dash, sim.
//
// Zone scoping: permissions grant writing by topic and partition, so with security on every
// writer is in the partitions of the zones it writes for (an edge agent: its own zone; the
// simulator: every zone; the trainer: "*", all of them); an edge agent's readers are in its own
// zone's partition, the others' in "*", and reading is granted the same way. Content
// filters on zone_id work as before. Access control refuses a writer in a partition its signed
// permissions do not grant, locally and at every remote reader; WriterScopes then refuses a
// sample whose zone_id is not among its writer's partitions, so zone A's agent cannot speak for
// zone B in a sample either. Without security no partition is set (the default partition), so a
// run without --security is unchanged.
#pragma once

#include <string>
#include <vector>

#include "core/util/status.h"

namespace plugtherm::dds {

inline constexpr const char* kTrainerIdentity = "trainer";
inline constexpr const char* kDashIdentity = "dash";
inline constexpr const char* kSimIdentity = "sim";
inline constexpr const char* kRevocationListFile = "crl.pem";
// The identity of the edge agent of `zone_id`.
std::string EdgeIdentity(const std::string& zone_id);

// One property of the participant QoS (name, value).
struct SecurityProperty {
  std::string name;
  std::string value;
};

// The participant properties that turn on authentication, access control and encryption for
// `identity`, with every file as an absolute file:// URI (Fast DDS reads the path after "file://"). NotFound names the first missing file;
// InvalidArgument an empty folder or an identity that is not a plain name.
Result<std::vector<SecurityProperty>> SecurityProperties(const std::string& dir, const std::string& identity);

// The one check of a security folder, wherever it comes in (flag or config key `key`): empty is
// "security off"; otherwise every file `identity` needs must be there.
Status CheckSecurityDir(const std::string& dir, const std::string& identity, const std::string& key);

}  // namespace plugtherm::dds
