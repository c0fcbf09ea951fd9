// SPDX-License-Identifier: Apache-2.0
// The identity certificate checked against the CA (and its revocation list) before a secured
// participant is created: Fast DDS 2.9 refuses an expired, foreign or revoked certificate with an
// empty "SECURITY Error" log line, so the reason is found and named here.
#pragma once

#include <filesystem>

#include "streak/core/result.hpp"

namespace streak::dds::detail {

// kConfig naming `certificate` and the reason (expired, not yet valid, not issued by `ca`, revoked
// by `crl`, ...) unless it verifies against `ca` now. With a `crl` (empty: none), the check is
// Fast DDS's own: the CRL must be the CA's, valid now, and must not list the certificate.
Status check_certificate(const std::filesystem::path& ca, const std::filesystem::path& certificate,
                         const std::filesystem::path& crl = {});

}  // namespace streak::dds::detail
