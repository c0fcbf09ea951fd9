// SPDX-License-Identifier: Apache-2.0
// The check every dataset file passes before it is read: a regular file (a FIFO would block the
// reader for ever, /dev/zero never ends) of at most kMaxInputBytes.
#pragma once

#include <filesystem>

#include "streak/core/result.hpp"

namespace streak::scene::detail {

// kIo naming the path: missing, not a regular file (after following symlinks) or too large.
Status check_input_file(const std::filesystem::path& path);

}  // namespace streak::scene::detail
