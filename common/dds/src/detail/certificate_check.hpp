// SPDX-License-Identifier: Apache-2.0
// The identity certificate checked against the CA before a secured participant is created: Fast
// DDS 2.9 refuses an expired or foreign certificate with an empty "SECURITY Error" log line, so
// the reason is found and named here.
#pragma once

#include <filesystem>

#include "streak/core/result.hpp"

namespace streak::dds::detail {

// kConfig naming `certificate` and the reason (expired, not yet valid, not issued by `ca`, ...)
// unless it verifies against `ca` now.
Status check_certificate(const std::filesystem::path& ca, const std::filesystem::path& certificate);

}  // namespace streak::dds::detail
