// SPDX-License-Identifier: Apache-2.0
// DDS Security for a participant (Fast DDS builtin plugins: PKI-DH authentication,
// Access-Permissions access control, AES-GCM-GMAC crypto), loaded from the folder that
// deploy/security/make-certs.sh writes:
//   DIR/ca/ca.pem                       the identity CA, which is also the permissions CA
//   DIR/ca/crl.pem                      its revocation list (used when present)
//   DIR/governance.p7s                  the domain rules, signed by the CA
//   DIR/IDENTITY/{cert,key}.pem         one identity per service, tool or robot
//   DIR/IDENTITY/permissions.p7s        what that identity may publish and subscribe, signed
#pragma once

#include <filesystem>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "streak/core/result.hpp"

namespace streak::dds {

struct SecurityConfig {
  std::string dir;       // the folder above; empty: DDS Security off
  std::string identity;  // the folder of this participant's identity inside dir, e.g. "predict"
};

// Sets the dds.sec.* properties of `qos` for config's identity (nothing when config.dir is
// empty), with the revocation list when DIR/ca/crl.pem exists: Fast DDS then refuses a peer whose
// certificate it lists. kConfig naming the file if one of the six files is missing, or if the
// certificate does not verify against the CA (and the revocation list) now: expired, not yet
// valid, another CA's, revoked, or the list unusable (expired, another CA's).
Status apply_security(const SecurityConfig& config,
                      eprosima::fastdds::dds::DomainParticipantQos& qos);

// For an entity that could not be created: "" unsecured, else " (may identity X ACTION it? see
// DIR/X/permissions.p7s)", since access control is the usual reason then.
std::string denial_hint(const SecurityConfig& config, const char* action);

}  // namespace streak::dds
