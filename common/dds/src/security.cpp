// SPDX-License-Identifier: Apache-2.0
// The dds.sec.* participant properties of Fast DDS 2.9 (names from its security documentation).
// The files are given as absolute file:// URIs, so a service's working directory does not matter.
#include "streak/dds/security.hpp"

#include <spdlog/spdlog.h>

#include "detail/certificate_check.hpp"

namespace streak::dds {
namespace {

namespace fs = std::filesystem;

Result<std::string> file_uri(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    return make_error(ErrorCode::kConfig,
                      "{}: missing (make the security folder with deploy/security/make-certs.sh)",
                      path.string());
  }
  // Fast DDS 2.9 reads only "file://" + path (a bare "file:" is "Unsupported URI format").
  return "file://" + fs::absolute(path, error).string();
}

}  // namespace

Status apply_security(const SecurityConfig& config,
                      eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (config.dir.empty()) return ok_status();
  if (config.identity.empty()) {
    return make_error(ErrorCode::kConfig, "DDS Security in {} needs an identity", config.dir);
  }
  const fs::path dir = config.dir;
  const fs::path identity = dir / config.identity;
  const std::pair<const char*, fs::path> files[] = {
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", dir / "ca" / "ca.pem"},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", identity / "cert.pem"},
      {"dds.sec.auth.builtin.PKI-DH.private_key", identity / "key.pem"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", dir / "ca" / "ca.pem"},
      {"dds.sec.access.builtin.Access-Permissions.governance", dir / "governance.p7s"},
      {"dds.sec.access.builtin.Access-Permissions.permissions", identity / "permissions.p7s"},
  };
  auto& properties = qos.properties().properties();
  properties.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  properties.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  properties.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  for (const auto& [name, path] : files) {
    auto uri = file_uri(path);
    if (!uri) return uri.error();
    properties.emplace_back(name, *uri);
  }
  // With the CA's revocation list, Fast DDS refuses a revoked peer in the handshake (and its own
  // revoked certificate); make-certs.sh always writes one, older folders may lack it.
  fs::path crl = dir / "ca" / "crl.pem";
  if (std::error_code error; fs::exists(crl, error)) {
    auto uri = file_uri(crl);
    if (!uri) return uri.error();
    properties.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", *uri);
  } else {
    crl.clear();
  }
  if (auto valid = detail::check_certificate(dir / "ca" / "ca.pem", identity / "cert.pem", crl);
      !valid) {
    return valid;
  }
  spdlog::debug("DDS Security on: identity {} from {}", config.identity, config.dir);
  return ok_status();
}

std::string denial_hint(const SecurityConfig& config, const char* action) {
  if (config.dir.empty()) return "";
  return fmt::format(" (may identity {} {} it? see {})", config.identity, action,
                     (fs::path(config.dir) / config.identity / "permissions.p7s").string());
}

}  // namespace streak::dds
