// SPDX-License-Identifier: Apache-2.0
// The pull scanner of detail/json_scan.hpp.
#include "detail/json_scan.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

namespace streak::scene::detail {

void JsonScanner::skip_space() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\r' ||
                                 text_[pos_] == '\t')) {
    ++pos_;
  }
}

Error JsonScanner::error(std::string_view what) const {
  return make_error(ErrorCode::kParse, "{}: byte {}: {}", label_, pos_, what);
}

bool JsonScanner::consume(char c) {
  skip_space();
  if (pos_ < text_.size() && text_[pos_] == c) {
    ++pos_;
    return true;
  }
  return false;
}

Status JsonScanner::expect(char c) {
  if (consume(c)) return ok_status();
  return error(pos_ >= text_.size() ? fmt::format("truncated document, expected '{}'", c)
                                    : fmt::format("expected '{}'", c));
}

Result<bool> JsonScanner::next_element(char closing) {
  if (consume(',')) return true;
  if (consume(closing)) return false;
  return error(pos_ >= text_.size() ? "truncated document"
                                    : fmt::format("expected ',' or '{}'", closing));
}

Status JsonScanner::skip_string() {
  // pos_ is just after the opening quote.
  while (pos_ < text_.size()) {
    const char* start = text_.data() + pos_;
    const void* quote = std::memchr(start, '"', text_.size() - pos_);
    if (quote == nullptr) break;
    const auto end = static_cast<std::size_t>(static_cast<const char*>(quote) - text_.data());
    std::size_t backslashes = 0;
    while (end - backslashes > pos_ && text_[end - backslashes - 1] == '\\') ++backslashes;
    pos_ = end + 1;
    if (backslashes % 2 == 0) return ok_status();
  }
  pos_ = text_.size();
  return error("truncated string");
}

Result<std::string_view> JsonScanner::string() {
  if (auto open = expect('"'); !open) return open.error();
  const std::size_t start = pos_;
  if (auto closed = skip_string(); !closed) return closed.error();
  return text_.substr(start, pos_ - 1 - start);
}

Result<double> JsonScanner::number() {
  skip_space();
  double value = 0.0;
  const char* begin = text_.data() + pos_;
  const auto [ptr, ec] = std::from_chars(begin, text_.data() + text_.size(), value);
  if (ec != std::errc() || ptr == begin || !std::isfinite(value)) return error("expected a number");
  pos_ += static_cast<std::size_t>(ptr - begin);
  return value;
}

Status JsonScanner::skip_value() {
  skip_space();
  if (pos_ >= text_.size()) return error("truncated document, expected a value");
  const char first = text_[pos_];
  if (first == '"') {
    ++pos_;
    return skip_string();
  }
  if (first != '{' && first != '[') {
    // A scalar: runs to the next delimiter.
    const std::size_t start = pos_;
    while (pos_ < text_.size() && std::strchr(",}] \n\r\t", text_[pos_]) == nullptr) ++pos_;
    if (pos_ == start) return error("expected a value");
    return ok_status();
  }
  std::size_t depth = 0;
  while (pos_ < text_.size()) {
    const char c = text_[pos_++];
    if (c == '"') {
      if (auto closed = skip_string(); !closed) return closed.error();
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      if (--depth == 0) return ok_status();
    }
  }
  return error("truncated document");
}

}  // namespace streak::scene::detail
