// engine/checkpoint: the byte streams keep doubles bit for bit, the checksums match their
// published check values, and the file format detects every corruption the issue names
// (a flipped byte anywhere, a truncated file, a wrong magic or version) with a message
// naming the file and what failed. The rotation keeps a valid checkpoint on disk even
// when the new one cannot be written (a "full disk" via RLIMIT_FSIZE, which works as root).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/checkpoint/checkpoint.hpp"
#include "engine/checkpoint/checksum.hpp"
#include "engine/output/atomic_file.hpp"

namespace claydem::engine::checkpoint {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

template <class F>
std::string errorOf(F action) {
  try {
    action();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(Checksum, PublishedCheckValues) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(crc32(""), 0u);
  // Incremental = whole.
  EXPECT_EQ(crc32("56789", crc32("1234")), 0xCBF43926u);
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(ByteStream, DoublesAndIntegersRoundTripBitForBit) {
  const double values[] = {0.0,
                           -0.0,
                           1.0 / 3.0,
                           std::nextafter(1.0, 2.0),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  ByteWriter out;
  out.tag("TEST");
  for (const double v : values) out.f64(v);
  out.u32(0xdeadbeefu);
  out.i64(-1234567890123LL);
  out.boolean(true);
  out.string(std::string("a\0b", 3));
  out.vec3(Vec3(1.5, -2.25, 1e-300));
  out.quat(Quat(0.5, -0.5, 0.5, -0.5));
  // Little-endian on every platform.
  EXPECT_EQ(out.bytes().substr(0, 4), "TEST");
  ByteReader in(out.bytes(), "test");
  in.tag("TEST");
  for (const double v : values) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(in.f64()), std::bit_cast<std::uint64_t>(v));
  }
  EXPECT_EQ(in.u32(), 0xdeadbeefu);
  EXPECT_EQ(in.i64(), -1234567890123LL);
  EXPECT_TRUE(in.boolean());
  EXPECT_EQ(in.string(), std::string("a\0b", 3));
  EXPECT_EQ(in.vec3(), Vec3(1.5, -2.25, 1e-300));
  const Quat q = in.quat();
  EXPECT_EQ(q.coeffs(), Quat(0.5, -0.5, 0.5, -0.5).coeffs());
  in.expectEnd();
}

TEST(ByteStream, ReadingPastTheEndOrAWrongTagThrows) {
  ByteWriter out;
  out.u32(7);
  ByteReader short_(out.bytes(), "f.bin");
  EXPECT_NE(errorOf([&] { short_.u64(); }).find("f.bin: the payload ends early"),
            std::string::npos);
  ByteReader tagged(out.bytes(), "f.bin");
  EXPECT_NE(errorOf([&] { tagged.tag("SIM1"); }).find("expected section 'SIM1'"),
            std::string::npos);
  // A count that cannot fit is refused before anything is allocated.
  ByteWriter huge;
  huge.u64(1ull << 60);
  ByteReader counted(huge.bytes(), "f.bin");
  EXPECT_NE(errorOf([&] { counted.count(8); }).find("does not fit"), std::string::npos);
}

class CheckpointFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("claydem_ckpt_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CheckpointFolder, EncodeDecodeAndMeta) {
  const std::string meta = "stage: compression\nstep: 42\n";
  const std::string payload("\x00\x01\x02payload", 10);
  const std::string bytes = encodeCheckpoint(meta, payload);
  EXPECT_EQ(bytes.size(), kHeaderBytes + meta.size() + payload.size());
  EXPECT_EQ(bytes.substr(0, 8), "CLAYCKPT");
  EXPECT_EQ(bytes.substr(kHeaderBytes, meta.size()), meta);  // readable with head -c
  const CheckpointData back = decodeCheckpoint(bytes, "x.bin");
  EXPECT_EQ(back.meta, meta);
  EXPECT_EQ(back.payload, payload);
  EXPECT_EQ(metaValue(meta, "stage"), "compression");
  EXPECT_EQ(metaValue(meta, "step"), "42");
  EXPECT_EQ(metaValue(meta, "level"), std::nullopt);
}

TEST_F(CheckpointFolder, EveryFlippedByteAndEveryTruncationIsDetected) {
  const std::string meta = "stage: sedimentation\nstep: 7\n";
  std::string payload;
  for (int k = 0; k < 300; ++k) payload.push_back(static_cast<char>(k * 37));
  const std::string good = encodeCheckpoint(meta, payload);
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    const std::string message = errorOf([&] { decodeCheckpoint(bad, "c.bin"); });
    EXPECT_EQ(message.rfind("c.bin: ", 0), 0u) << "byte " << at << ": " << message;
  }
  for (std::size_t length = 0; length < good.size(); ++length) {
    const std::string message =
        errorOf([&] { decodeCheckpoint(std::string_view(good).substr(0, length), "c.bin"); });
    EXPECT_NE(message.find("truncated"), std::string::npos) << length << ": " << message;
  }
  EXPECT_NE(errorOf([&] { decodeCheckpoint(good + "x", "c.bin"); }).find("wrong length"),
            std::string::npos);
  // The messages say what failed.
  std::string flipped = good;
  flipped.back() = static_cast<char>(flipped.back() ^ 1);
  EXPECT_NE(errorOf([&] { decodeCheckpoint(flipped, "c.bin"); }).find("payload checksum mismatch"),
            std::string::npos);
  std::string magic = good;
  magic[0] = 'X';
  EXPECT_EQ(errorOf([&] { decodeCheckpoint(magic, "c.bin"); }),
            "c.bin: not a claydem checkpoint (bad magic)");
  std::string version = good;
  version[8] = 9;
  EXPECT_EQ(
      errorOf([&] { decodeCheckpoint(version, "c.bin"); }),
      "c.bin: format version 9, this claydem reads version " + std::to_string(kFormatVersion));
  EXPECT_NE(errorOf([&] { readCheckpoint((dir_ / "none.bin").string()); }).find("cannot open"),
            std::string::npos);
}

TEST_F(CheckpointFolder, RotationKeepsThePreviousOne) {
  const std::string folder = dir_.string();
  writeCheckpoint(folder, "step: 1\n", "one");
  EXPECT_TRUE(fs::exists(dir_ / kLatestName));
  EXPECT_FALSE(fs::exists(dir_ / kPreviousName));
  writeCheckpoint(folder, "step: 2\n", "two");
  writeCheckpoint(folder, "step: 3\n", "three");
  EXPECT_EQ(readCheckpoint((dir_ / kLatestName).string()).payload, "three");
  EXPECT_EQ(readCheckpoint((dir_ / kPreviousName).string()).payload, "two");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 2);  // no temporary left
}

// The latest checkpoint never disappears, not even for the moment between the rotation's
// renames (a SIGKILL there used to leave only checkpoint.prev.bin): a reader polling the
// folder while checkpoints are written always finds checkpoint.bin, complete and valid.
TEST_F(CheckpointFolder, TheLatestCheckpointIsOnDiskAtEveryMoment) {
  const std::string folder = dir_.string();
  writeCheckpoint(folder, "step: 0\n", std::string(4096, '0'));
  std::atomic<bool> done{false};
  std::atomic<int> reads{0}, missing{0}, invalid{0};
  std::thread reader([&] {
    while (!done.load()) {
      std::ifstream in(dir_ / kLatestName, std::ios::binary);
      if (!in) {
        ++missing;
        continue;
      }
      std::ostringstream bytes;
      bytes << in.rdbuf();
      try {
        decodeCheckpoint(bytes.str(), "checkpoint.bin");
      } catch (const std::runtime_error&) {
        ++invalid;
      }
      ++reads;
    }
  });
  for (int k = 1; k <= 400; ++k) {
    writeCheckpoint(folder, "step: " + std::to_string(k) + "\n", std::string(4096, 'a' + k % 26));
  }
  done = true;
  reader.join();
  EXPECT_GT(reads.load(), 0);
  EXPECT_EQ(missing.load(), 0);
  EXPECT_EQ(invalid.load(), 0);
  EXPECT_EQ(metaValue(readCheckpoint((dir_ / kLatestName).string()).meta, "step"), "400");
  EXPECT_EQ(metaValue(readCheckpoint((dir_ / kPreviousName).string()).meta, "step"), "399");
}

TEST_F(CheckpointFolder, AFullDiskKeepsBothCheckpointsIntact) {
  const std::string folder = dir_.string();
  writeCheckpoint(folder, "step: 1\n", "one");
  writeCheckpoint(folder, "step: 2\n", "two");
  const std::string latest = readAll(dir_ / kLatestName);
  const std::string previous = readAll(dir_ / kPreviousName);

  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message =
      errorOf([&] { writeCheckpoint(folder, "step: 3\n", std::string(1 << 16, 'x')); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);

  EXPECT_EQ(message, "cannot write " + folder + "/checkpoint.bin: File too large");
  EXPECT_EQ(readAll(dir_ / kLatestName), latest);
  EXPECT_EQ(readAll(dir_ / kPreviousName), previous);
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 2);
}

TEST_F(CheckpointFolder, AnUnwritableFolderIsReported) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  writeCheckpoint(locked.string(), "step: 1\n", "one");
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string message = errorOf([&] { writeCheckpoint(locked.string(), "s\n", "two"); });
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_EQ(message, "cannot write " + locked.string() + "/checkpoint.bin: Permission denied");
  EXPECT_EQ(readCheckpoint((locked / kLatestName).string()).payload, "one");
}

TEST(TemporaryNames, LeftoversOfAKilledRunAreRecognised) {
  EXPECT_EQ(temporaryNameFor("a/b.csv"), "a/b.csv.tmp." + std::to_string(::getpid()));
  EXPECT_TRUE(isTemporaryName("compression.csv.tmp.12345"));
  EXPECT_TRUE(isTemporaryName("checkpoint.bin.tmp.1"));
  EXPECT_FALSE(isTemporaryName("compression.csv"));
  EXPECT_FALSE(isTemporaryName("a.tmp."));
  EXPECT_FALSE(isTemporaryName("a.tmp.12x"));
}

}  // namespace
}  // namespace claydem::engine::checkpoint
