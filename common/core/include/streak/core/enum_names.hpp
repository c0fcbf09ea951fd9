// SPDX-License-Identifier: Apache-2.0
// Parsing an option's text back into an enum by the enum's own name function, so each enum's
// names are written once (in its *_name switch) and every parser gives the same kind of error.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "streak/core/result.hpp"

namespace streak {

// The value among `values` whose name(value) is text, else kConfig "unknown WHAT 'text' (a, b
// or c)".
template <class Enum, std::size_t N>
Result<Enum> parse_enum(std::string_view text, const std::array<Enum, N>& values,
                        const char* (*name)(Enum), std::string_view what) {
  std::string known;
  for (std::size_t i = 0; i < N; ++i) {
    if (text == name(values[i])) return values[i];
    known += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(name(values[i]));
  }
  return make_error(ErrorCode::kConfig, "unknown {} '{}' ({})", what, text, known);
}

}  // namespace streak
