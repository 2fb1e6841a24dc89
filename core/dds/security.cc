#include "core/dds/security.h"

#include <filesystem>
#include <fmt/format.h>

namespace plugtherm::dds {
namespace fs = std::filesystem;

std::string EdgeIdentity(const std::string& zone_id) { return "edge-" + zone_id; }

namespace {

// An identity is a folder name inside DIR: no separator, no "." or "..".
Status CheckIdentityName(const std::string& identity) {
  if (identity.empty() || identity == "." || identity == ".." || identity.find('/') != std::string::npos)
    return Status::InvalidArgument(fmt::format("security: identity '{}' is not a plain name", identity));
  return Status::Ok();
}

Result<std::string> FileUri(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    return Status::NotFound(fmt::format("security: {} is missing (deploy/security/make-pki.sh makes it)", file.string()));
  return "file://" + fs::absolute(file, ec).lexically_normal().string();
}

}  // namespace

Result<std::vector<SecurityProperty>> SecurityProperties(const std::string& dir, const std::string& identity) {
  if (dir.empty()) return Status::InvalidArgument("security: the security folder is empty");
  if (Status s = CheckIdentityName(identity); !s.ok()) return s;
  const fs::path root(dir), own = root / identity;
  const std::pair<const char*, fs::path> files[] = {
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", root / "ca.cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", own / "cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", own / "key.pem"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", root / "ca.cert.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance", root / "governance.p7s"},
      {"dds.sec.access.builtin.Access-Permissions.permissions", own / "permissions.p7s"},
  };
  std::vector<SecurityProperty> props = {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
                                         {"dds.sec.access.plugin", "builtin.Access-Permissions"},
                                         {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
  for (const auto& [name, file] : files) {
    auto uri = FileUri(file);
    if (!uri.ok()) return uri.status();
    props.push_back({name, *uri});
  }
  // The house's revocation list, once make-pki.sh has revoked an identity: a participant that
  // has it refuses every certificate it lists.
  if (std::error_code ec; fs::exists(root / kRevocationListFile, ec)) {
    auto uri = FileUri(root / kRevocationListFile);
    if (!uri.ok()) return uri.status();
    props.push_back({"dds.sec.auth.builtin.PKI-DH.identity_crl", *uri});
  }
  return props;
}

Status CheckSecurityDir(const std::string& dir, const std::string& identity, const std::string& key) {
  if (dir.empty()) return Status::Ok();
  auto props = SecurityProperties(dir, identity);
  if (!props.ok()) {
    // The key names the subject: "edge: security_dir: /x/ca.cert.pem is missing", not "...: security: ...".
    std::string message = props.status().message();
    const std::string prefix = "security: ";
    if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
    return Status::InvalidArgument(fmt::format("{}: {}", key, message));
  }
  return Status::Ok();
}

}  // namespace plugtherm::dds
