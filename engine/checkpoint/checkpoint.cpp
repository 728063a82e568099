#include "engine/checkpoint/checkpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/checkpoint/checksum.hpp"
#include "engine/output/atomic_file.hpp"

namespace claydem::engine::checkpoint {
namespace {

std::uint32_t readU32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + k])) << (8 * k);
  return v;
}

std::uint64_t readU64(std::string_view b, std::size_t at) {
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[at + k])) << (8 * k);
  return v;
}

std::string hex32(std::uint32_t v) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%08x", v);
  return buffer;
}

}  // namespace

std::string encodeCheckpoint(std::string_view meta, std::string_view payload) {
  ByteWriter header;
  for (const char c : kMagic) header.u8(static_cast<std::uint8_t>(c));
  header.u32(kFormatVersion);
  header.u32(static_cast<std::uint32_t>(meta.size()));
  header.u64(payload.size());
  header.u32(crc32(payload));
  const std::uint32_t headerCrc = crc32(meta, crc32(header.bytes()));
  header.u32(headerCrc);
  std::string out = header.take();
  out.append(meta);
  out.append(payload);
  return out;
}

CheckpointData decodeCheckpoint(std::string_view bytes, const std::string& path) {
  const auto fail = [&](const std::string& what) -> CheckpointData {
    throw CheckpointError(path + ": " + what);
  };
  if (bytes.size() < kHeaderBytes) {
    return fail("truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the " +
                std::to_string(kHeaderBytes) + "-byte header");
  }
  if (bytes.substr(0, kMagic.size()) != kMagic) return fail("not a claydem checkpoint (bad magic)");
  const std::uint32_t version = readU32(bytes, 8);
  if (version != kFormatVersion) {
    return fail("format version " + std::to_string(version) + ", this claydem reads version " +
                std::to_string(kFormatVersion));
  }
  const std::uint64_t metaLength = readU32(bytes, 12);
  const std::uint64_t payloadLength = readU64(bytes, 16);
  const std::uint64_t expected = kHeaderBytes + metaLength + payloadLength;
  if (metaLength > bytes.size() || payloadLength > bytes.size() || expected != bytes.size()) {
    return fail((bytes.size() < expected ? "truncated: " : "wrong length: ") +
                std::to_string(bytes.size()) + " bytes, the header announces " +
                std::to_string(expected));
  }
  const std::string_view meta = bytes.substr(kHeaderBytes, metaLength);
  const std::string_view payload = bytes.substr(kHeaderBytes + metaLength);
  const std::uint32_t headerCrc = crc32(meta, crc32(bytes.substr(0, 28)));
  if (headerCrc != readU32(bytes, 28)) {
    return fail("header checksum mismatch (stored " + hex32(readU32(bytes, 28)) + ", computed " +
                hex32(headerCrc) + "): the header or meta part is corrupt");
  }
  const std::uint32_t payloadCrc = crc32(payload);
  if (payloadCrc != readU32(bytes, 24)) {
    return fail("payload checksum mismatch (stored " + hex32(readU32(bytes, 24)) + ", computed " +
                hex32(payloadCrc) + "): the payload is corrupt");
  }
  return CheckpointData{std::string(meta), std::string(payload)};
}

CheckpointData readCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw CheckpointError(path + ": read error");
  const std::string bytes = content.str();
  return decodeCheckpoint(bytes, path);
}

void writeCheckpoint(const std::string& folder, std::string_view meta, std::string_view payload) {
  const std::string latest = folder + "/" + kLatestName;
  const std::string previous = folder + "/" + kPreviousName;
  // 1. The new file, complete and fsync'ed, under a temporary name (both old ones intact).
  const std::string temporary = writeTemporaryFile(latest, encodeCheckpoint(meta, payload));
  // 2. previous := latest, without ever removing latest: a hard link to it under a temporary
  //    name, renamed over previous (atomic). A file system without hard links falls back to
  //    renaming latest itself, which leaves a moment without checkpoint.bin (resume then
  //    reads checkpoint.prev.bin).
  std::error_code ec;
  if (std::filesystem::exists(latest, ec)) {
    const std::string link = temporaryNameFor(previous);
    ::unlink(link.c_str());
    const bool linked = ::link(latest.c_str(), link.c_str()) == 0;
    const std::string& from = linked ? link : latest;
    if (std::rename(from.c_str(), previous.c_str()) != 0) {
      const int error = errno;
      ::remove(temporary.c_str());
      if (linked) ::unlink(link.c_str());
      throw OutputError("cannot write " + previous + ": " + std::strerror(error));
    }
  }
  // 3. temporary -> latest (atomic: a reader sees the old latest or the new one).
  renameDurably(temporary, latest);
}

std::optional<std::string> metaValue(std::string_view meta, std::string_view key) {
  std::size_t start = 0;
  while (start < meta.size()) {
    std::size_t end = meta.find('\n', start);
    if (end == std::string_view::npos) end = meta.size();
    const std::string_view line = meta.substr(start, end - start);
    if (line.size() > key.size() + 1 && line.substr(0, key.size()) == key &&
        line[key.size()] == ':') {
      std::string_view value = line.substr(key.size() + 1);
      while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
      return std::string(value);
    }
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace claydem::engine::checkpoint
