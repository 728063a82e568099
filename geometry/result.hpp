// Result<T>: the value of a construction that can fail on bad input (a degenerate polygon,
// a malformed quantity), or the message saying why it failed. STYLE 7: failed construction
// returns a result whose message carries the offending value.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace claydem {

template <class T>
class Result {
 public:
  static Result success(T value) { return Result(std::move(value), {}); }
  static Result failure(std::string message) { return Result(std::nullopt, std::move(message)); }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }

  const T& value() const& {
    if (!value_) throw std::logic_error("Result::value() on failure: " + error_);
    return *value_;
  }
  T&& value() && {
    if (!value_) throw std::logic_error("Result::value() on failure: " + error_);
    return std::move(*value_);
  }

 private:
  Result(std::optional<T> value, std::string error)
      : value_(std::move(value)), error_(std::move(error)) {}
  std::optional<T> value_;
  std::string error_;
};

}  // namespace claydem
