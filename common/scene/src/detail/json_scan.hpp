// SPDX-License-Identifier: Apache-2.0
// A minimal pull scanner for the raw routine files. They are large (about 820 MB of JSON for the
// five HOMER households, mostly node records we do not need), so instead of building an
// nlohmann DOM (about 15 s) we read only "times" and the edges and skip everything else by
// bracket matching (skipped values are only checked for balanced brackets and closed strings).
// Small documents (classes.json, info.json) use nlohmann::json.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "streak/core/result.hpp"

namespace streak::scene::detail {

class JsonScanner {
 public:
  // label names the document in errors ("FILE: byte OFFSET: reason").
  JsonScanner(std::string label, std::string_view text) : label_(std::move(label)), text_(text) {}

  // Skips white space; consumes c and returns true if it is next.
  bool consume(char c);
  // Like consume, but an error if c is not next.
  Status expect(char c);
  // After the first element of an object or array: true if a ',' follows, false if the closing
  // character does, an error otherwise.
  Result<bool> next_element(char closing);
  // A string without its quotes; escapes are left as written (keys and relation names have none).
  Result<std::string_view> string();
  Result<double> number();
  // Skips one value of any kind.
  Status skip_value();
  // The kParse error at the current position.
  Error error(std::string_view what) const;

 private:
  void skip_space();
  Status skip_string();

  std::string label_;
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace streak::scene::detail
