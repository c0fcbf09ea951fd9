// SPDX-License-Identifier: Apache-2.0
// Whole-file CSV reading with std::from_chars number parsing (locale-free and fast: the HOMER
// event logs are about 1.4 MB and are read in a few milliseconds).
#include "detail/csv_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "detail/input_file.hpp"

namespace streak::scene::detail {

CsvReader::CsvReader(std::string label, std::string text)
    : label_(std::move(label)), text_(std::move(text)) {}

Result<CsvReader> CsvReader::open(const std::filesystem::path& path) {
  if (Status readable = check_input_file(path); !readable) return readable.error();
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(ErrorCode::kIo, "{}: cannot open file", path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return make_error(ErrorCode::kIo, "{}: read error", path.string());
  return CsvReader(path.string(), std::move(buffer).str());
}

CsvReader CsvReader::from_text(std::string label, std::string text) {
  return CsvReader(std::move(label), std::move(text));
}

bool CsvReader::next_line(std::string_view& out, bool& had_newline) {
  if (pos_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', pos_);
  had_newline = end != std::string::npos;
  const std::size_t stop = had_newline ? end : text_.size();
  out = std::string_view(text_).substr(pos_, stop - pos_);
  if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
  pos_ = had_newline ? end + 1 : text_.size();
  ++line_;
  return true;
}

Status CsvReader::expect_header(std::string_view header) {
  std::string_view first;
  bool had_newline = false;
  if (!next_line(first, had_newline)) {
    return make_error(ErrorCode::kParse, "{}:1: empty file, expected header '{}'", label_, header);
  }
  if (first != header) {
    return make_error(ErrorCode::kParse, "{}:1: expected header '{}', got '{}'", label_, header,
                      first);
  }
  return ok_status();
}

Result<bool> CsvReader::next_row(std::size_t n_columns) {
  std::string_view row;
  bool had_newline = false;
  if (!next_line(row, had_newline)) return false;
  if (row.empty()) {
    if (!had_newline && pos_ >= text_.size()) return false;
    return make_error(ErrorCode::kParse, "{}: blank line", where());
  }
  fields_.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = row.find(',', start);
    fields_.push_back(row.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (fields_.size() != n_columns) {
    if (!had_newline && fields_.size() < n_columns) {
      return make_error(ErrorCode::kParse,
                        "{}: truncated last line (no trailing newline, {} of {} columns)", where(),
                        fields_.size(), n_columns);
    }
    return make_error(ErrorCode::kParse, "{}: expected {} columns, got {}", where(), n_columns,
                      fields_.size());
  }
  return true;
}

std::string CsvReader::where() const { return fmt::format("{}:{}", label_, line_); }

Result<double> CsvReader::real(std::size_t i, std::string_view column) const {
  const std::string_view text = fields_[i];
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
      !std::isfinite(value)) {
    return make_error(ErrorCode::kParse, "{}: column {}: '{}' is not a number", where(), column,
                      text);
  }
  return value;
}

Result<std::int32_t> CsvReader::integer(std::size_t i, std::string_view column) const {
  const std::string_view text = fields_[i];
  std::int32_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    return make_error(ErrorCode::kParse, "{}: column {}: '{}' is not an integer", where(), column,
                      text);
  }
  return value;
}

}  // namespace streak::scene::detail
