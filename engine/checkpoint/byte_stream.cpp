#include "engine/checkpoint/byte_stream.hpp"

#include <bit>
#include <cstring>

namespace claydem::engine::checkpoint {

// Little-endian on every host: a plain copy where the host is little-endian (the common
// case, and 10x faster than byte by byte for a 1 MB payload), shifts otherwise.
void ByteWriter::u32(std::uint32_t value) {
  if constexpr (std::endian::native == std::endian::little) {
    char raw[4];
    std::memcpy(raw, &value, 4);
    bytes_.append(raw, 4);
  } else {
    for (int b = 0; b < 4; ++b) bytes_.push_back(static_cast<char>((value >> (8 * b)) & 0xffu));
  }
}

void ByteWriter::u64(std::uint64_t value) {
  if constexpr (std::endian::native == std::endian::little) {
    char raw[8];
    std::memcpy(raw, &value, 8);
    bytes_.append(raw, 8);
  } else {
    for (int b = 0; b < 8; ++b) bytes_.push_back(static_cast<char>((value >> (8 * b)) & 0xffu));
  }
}

void ByteWriter::f64(double value) { u64(std::bit_cast<std::uint64_t>(value)); }

void ByteWriter::vec3(const Vec3& v) {
  for (int a = 0; a < 3; ++a) f64(v[a]);
}

void ByteWriter::quat(const Quat& q) {
  f64(q.w());
  f64(q.x());
  f64(q.y());
  f64(q.z());
}

void ByteWriter::mat3(const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) f64(m(r, c));
}

void ByteWriter::string(std::string_view text) {
  u64(text.size());
  bytes_.append(text.data(), text.size());
}

void ByteWriter::tag(std::string_view fourLetters) {
  for (std::size_t k = 0; k < 4; ++k)
    bytes_.push_back(k < fourLetters.size() ? fourLetters[k] : ' ');
}

void ByteReader::fail(const std::string& message) const {
  throw CheckpointError(what_ + ": " + message + " (at payload byte " + std::to_string(offset_) +
                        " of " + std::to_string(data_.size()) + ")");
}

const char* ByteReader::take(std::size_t n) {
  if (n > remaining()) {
    fail("the payload ends early: " + std::to_string(n) + " more bytes needed, " +
         std::to_string(remaining()) + " left");
  }
  const char* p = data_.data() + offset_;
  offset_ += n;
  return p;
}

std::uint8_t ByteReader::u8() { return static_cast<std::uint8_t>(*take(1)); }

std::uint32_t ByteReader::u32() {
  const char* p = take(4);
  std::uint32_t value = 0;
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(&value, p, 4);
    return value;
  }
  for (int b = 0; b < 4; ++b)
    value |= static_cast<std::uint32_t>(static_cast<unsigned char>(p[b])) << (8 * b);
  return value;
}

std::uint64_t ByteReader::u64() {
  const char* p = take(8);
  std::uint64_t value = 0;
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(&value, p, 8);
    return value;
  }
  for (int b = 0; b < 8; ++b)
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[b])) << (8 * b);
  return value;
}

double ByteReader::f64() { return std::bit_cast<double>(u64()); }

bool ByteReader::boolean() {
  const std::uint8_t value = u8();
  if (value > 1) fail("a flag holds " + std::to_string(value) + ", not 0 or 1");
  return value == 1;
}

Vec3 ByteReader::vec3() {
  Vec3 v;
  for (int a = 0; a < 3; ++a) v[a] = f64();
  return v;
}

Quat ByteReader::quat() {
  const double w = f64(), x = f64(), y = f64(), z = f64();
  return Quat(w, x, y, z);
}

Mat3 ByteReader::mat3() {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = f64();
  return m;
}

std::string ByteReader::string() {
  const std::size_t n = count(1);
  const char* p = take(n);
  return std::string(p, n);
}

void ByteReader::tag(std::string_view fourLetters) {
  const char* p = take(4);
  if (std::string_view(p, 4) != fourLetters) {
    fail("expected section '" + std::string(fourLetters) + "', found '" + std::string(p, 4) + "'");
  }
}

std::size_t ByteReader::count(std::size_t itemBytes) {
  const std::uint64_t n = u64();
  if (itemBytes > 0 && n > remaining() / itemBytes) {
    fail("a count of " + std::to_string(n) + " items does not fit in the " +
         std::to_string(remaining()) + " bytes left");
  }
  return static_cast<std::size_t>(n);
}

void ByteReader::expectEnd() const {
  if (remaining() != 0) fail(std::to_string(remaining()) + " unread bytes at the end");
}

}  // namespace claydem::engine::checkpoint
