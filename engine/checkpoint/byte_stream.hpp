// Byte streams of the checkpoint payload (docs/checkpoints.md): fixed-width little-endian
// integers and doubles stored as their exact IEEE-754 bit patterns, so that a restored run
// continues bit for bit. The reader checks every length against what is left and throws
// CheckpointError instead of reading past the end.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/types.hpp"

namespace claydem::engine::checkpoint {

// A checkpoint that cannot be used: unreadable, truncated, corrupt, from another format
// version or another scenario. The message names the file and what failed.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(static_cast<char>(value)); }
  void u32(std::uint32_t value);
  void u64(std::uint64_t value);
  void i64(std::int64_t value) { u64(static_cast<std::uint64_t>(value)); }
  void i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
  void f64(double value);  // the exact bit pattern
  void boolean(bool value) { u8(value ? 1 : 0); }
  void vec3(const Vec3& v);
  void quat(const Quat& q);            // w, x, y, z
  void mat3(const Mat3& m);            // row-major
  void string(std::string_view text);  // length (u64) then the bytes
  // A four-letter section tag, checked on reading so that a misaligned payload is caught
  // where it goes wrong.
  void tag(std::string_view fourLetters);

  void reserve(std::size_t bytes) { bytes_.reserve(bytes); }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  // `what` names the data in error messages (e.g. the checkpoint's path).
  ByteReader(std::string_view data, std::string what) : data_(data), what_(std::move(what)) {}

  std::uint8_t u8();
  std::uint32_t u32();
  std::uint64_t u64();
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64();
  bool boolean();
  Vec3 vec3();
  Quat quat();
  Mat3 mat3();
  std::string string();
  void tag(std::string_view fourLetters);
  // A count of items of at least `itemBytes` bytes each that must fit in what is left.
  std::size_t count(std::size_t itemBytes);

  std::size_t remaining() const { return data_.size() - offset_; }
  // Throws unless every byte was read.
  void expectEnd() const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  const char* take(std::size_t n);
  std::string_view data_;
  std::size_t offset_ = 0;
  std::string what_;
};

}  // namespace claydem::engine::checkpoint
