// SPDX-License-Identifier: Apache-2.0
// Result<T>: a value or an Error for failures that can happen in correct programs (I/O, bad
// input, SQLite, DDS entity creation). std::expected is C++23; this is the small subset we use.
#pragma once

#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>

namespace streak {

enum class ErrorCode {
  kIo,          // a file or directory cannot be opened, read or written
  kParse,       // malformed or truncated input (a row, a JSON document, a header)
  kValidation,  // well-formed input that breaks a rule (unknown id, time going backwards, ...)
  kConfig,      // a flag or setting out of range
  kStorage,     // SQLite failure
  kDds,         // a DDS entity could not be created
  kState,       // an operation that does not fit the object's current state
};

// What went wrong, with a message that names the place (file:line, sample) and the reason.
struct Error {
  ErrorCode code;
  std::string message;
};

template <class... Args>
Error make_error(ErrorCode code, fmt::format_string<Args...> format, Args&&... args) {
  return Error{code, fmt::format(format, std::forward<Args>(args)...)};
}

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : storage_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : storage_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(storage_); }
  const T& value() const& { return std::get<T>(storage_); }
  T&& value() && { return std::get<T>(std::move(storage_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { return std::get<Error>(storage_); }

 private:
  std::variant<T, Error> storage_;
};

// Result<void>: success or an Error.
struct Ok {};
using Status = Result<Ok>;
inline Status ok_status() { return Ok{}; }

}  // namespace streak
