// SPDX-License-Identifier: Apache-2.0
// Whether a certificate subject is the one a participant authenticated with. Fast DDS 2.9 never
// checks the subject a participant announces in its identity token (PKIDH::validate_remote_identity
// leaves it out), but its handshake does check that bits 1-47 of the participant's GUID prefix
// are the first 47 bits of SHA-256 over the DER subject of the certificate it proved it holds
// (DDS Security 1.1, 9.3.1.1, "adjusted participant key"). So a subject whose hash gives the
// prefix of an authenticated participant is that participant's certificate subject.
#pragma once

#include <string_view>

#include <fastdds/rtps/common/GuidPrefix_t.hpp>

namespace streak::dds::detail {

// `subject` in OpenSSL's one-line form ("/O=STREAK/OU=train/CN=train", as in a PKI-DH identity
// token's dds.cert.sn), encoded as `openssl req` and `openssl ca` encode it (UTF8String values);
// false for a subject that cannot be parsed.
bool subject_matches_participant_key(std::string_view subject,
                                     const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

}  // namespace streak::dds::detail
