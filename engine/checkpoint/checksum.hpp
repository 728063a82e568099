// Checksums of the checkpoint file (docs/checkpoints.md), written here rather than taken
// from a library: CRC-32 (the IEEE 802.3 polynomial, reflected, as in zlib and PNG) over the
// header and over the payload, which detects every burst error up to 32 bits and any
// single flipped byte; and the 64-bit FNV-1a hash that fingerprints the resolved scenario.
#pragma once

#include <cstdint>
#include <string_view>

namespace claydem::engine::checkpoint {

// CRC-32 of `data`, continuing from `crc` (0 to start). crc32("123456789") = 0xCBF43926.
std::uint32_t crc32(std::string_view data, std::uint32_t crc = 0);

// 64-bit FNV-1a. fnv1a64("") = 0xcbf29ce484222325, fnv1a64("a") = 0xaf63dc4c8601ec8c.
std::uint64_t fnv1a64(std::string_view data);

}  // namespace claydem::engine::checkpoint
