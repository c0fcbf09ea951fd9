// SPDX-License-Identifier: Apache-2.0
// A small reader for the dataset's plain CSV files (no quoting: no field of these files holds a
// comma). It reads a whole file at once, checks the header, then yields one row of fields at a
// time. Every error names the file and line ("FILE:LINE: reason"), including a truncated last
// line (no trailing newline and too few columns).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "streak/core/result.hpp"

namespace streak::scene::detail {

class CsvReader {
 public:
  // Reads the whole file; kIo if it cannot be read.
  static Result<CsvReader> open(const std::filesystem::path& path);
  // For tests and in-memory sources: label is what error messages call the file.
  static CsvReader from_text(std::string label, std::string text);

  // Line 1 must be exactly header (a trailing '\r' is ignored); kParse otherwise, also for an
  // empty file.
  Status expect_header(std::string_view header);

  // Moves to the next data row and splits it into exactly n_columns fields. Returns false at the
  // end of the file; kParse for a blank line or a wrong column count.
  Result<bool> next_row(std::size_t n_columns);

  std::string_view field(std::size_t i) const { return fields_[i]; }
  std::int32_t line() const { return line_; }
  const std::string& label() const { return label_; }
  // "FILE:LINE" of the current row.
  std::string where() const;

  // Field i parsed whole as a number; kParse naming the column otherwise.
  Result<double> real(std::size_t i, std::string_view column) const;
  Result<std::int32_t> integer(std::size_t i, std::string_view column) const;

 private:
  CsvReader(std::string label, std::string text);
  // The next line without its '\n' (and '\r'); false at the end.
  bool next_line(std::string_view& out, bool& had_newline);

  std::string label_;
  std::string text_;
  std::size_t pos_ = 0;
  std::int32_t line_ = 0;
  std::vector<std::string_view> fields_;
};

}  // namespace streak::scene::detail
