// Checkpoint files (issue 4; docs/checkpoints.md): everything a run needs to continue bit
// for bit, in one file with a checked header.
//
// Layout (integers little-endian):
//   0  magic "CLAYCKPT" (8 bytes)
//   8  u32 format version (kFormatVersion)
//  12  u32 M, the length of the meta text
//  16  u64 P, the length of the payload
//  24  u32 CRC-32 of the payload
//  28  u32 CRC-32 of bytes 0..27 followed by the meta text
//  32  meta: M bytes of "key: value" lines (stage, level, step, time written, scenario hash),
//      readable with `head -c 400 checkpoint.bin` and printed by `claydem status`
//  32+M  payload: P bytes (byte_stream.hpp), written by the protocol
// The file is exactly 32 + M + P bytes long; anything else is refused.
//
// Rotation: a run folder holds checkpoint.bin (the latest) and checkpoint.prev.bin (the one
// before). A new checkpoint is written to a temporary file and fsync'ed; then a hard link
// to checkpoint.bin replaces checkpoint.prev.bin and the temporary replaces checkpoint.bin,
// both by rename(2). So at every instant checkpoint.bin exists and is complete and valid,
// and so is checkpoint.prev.bin once a second checkpoint was written.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/checkpoint/byte_stream.hpp"

namespace claydem::engine::checkpoint {

inline constexpr std::string_view kMagic = "CLAYCKPT";
// 2: the scaled mass is per axis (3 doubles per body instead of 1).
// 4: a stiffness patch carries its shear spring's point, its slip direction and its
//    geometric stiffness apart.
// 5: the protocol state carries the top wall servo's follow rate.
inline constexpr std::uint32_t kFormatVersion = 6;
inline constexpr std::size_t kHeaderBytes = 32;
inline constexpr const char* kLatestName = "checkpoint.bin";
inline constexpr const char* kPreviousName = "checkpoint.prev.bin";

struct CheckpointData {
  std::string meta;     // "key: value\n" lines
  std::string payload;  // the protocol's state
};

// The bytes of a checkpoint file.
std::string encodeCheckpoint(std::string_view meta, std::string_view payload);
// Checks the magic, version, lengths and both checksums; throws CheckpointError
// "<path>: <what failed>".
CheckpointData decodeCheckpoint(std::string_view bytes, const std::string& path);
// Reads and decodes a file; CheckpointError also for a missing or unreadable file.
CheckpointData readCheckpoint(const std::string& path);

// Writes a new latest checkpoint in `folder` with the rotation above. Throws OutputError
// (engine/output/atomic_file.hpp) if the disk refuses; the checkpoints already there are then
// kept as they were.
void writeCheckpoint(const std::string& folder, std::string_view meta, std::string_view payload);

// The value of "key: value" in a meta text; nullopt if the key is absent.
std::optional<std::string> metaValue(std::string_view meta, std::string_view key);

}  // namespace claydem::engine::checkpoint
