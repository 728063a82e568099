// engine/output/atomic_file: the target holds either the old or the complete new content;
// on failure the error names the path and the OS error, the temporary file is gone and the
// old target is untouched. The tests run as root, so permissions cannot make a folder
// unwritable: failures are provoked with a parent that is a regular file, a target that is
// a folder (rename fails after the temporary was written) and RLIMIT_FSIZE (a "full disk"
// during the write).
#include "engine/output/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace claydem::engine {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> listFolder(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The message of the std::runtime_error thrown by `action`, or "" if none was thrown.
template <class F>
std::string errorOf(F action) {
  try {
    action();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("claydem_atomic_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

TEST_F(AtomicFileTest, WritesAndReplacesTheContent) {
  const fs::path target = folder_ / "summary.json";
  writeFileAtomically(target.string(), "{\"old\": 1}\n");
  EXPECT_EQ(readAll(target), "{\"old\": 1}\n");
  writeFileAtomically(target.string(), "{\"new\": 2}\n");
  EXPECT_EQ(readAll(target), "{\"new\": 2}\n");
  EXPECT_EQ(listFolder(folder_), std::vector<std::string>{"summary.json"});  // no temporary left
}

TEST_F(AtomicFileTest, EmptyAndBinaryContent) {
  const fs::path target = folder_ / "data.bin";
  writeFileAtomically(target.string(), "");
  EXPECT_TRUE(fs::exists(target));
  EXPECT_EQ(fs::file_size(target), 0u);
  const std::string binary("a\0b\nc", 5);
  writeFileAtomically(target.string(), binary);
  EXPECT_EQ(readAll(target), binary);
}

TEST_F(AtomicFileTest, ParentThatIsAFileThrowsAndLeavesNothing) {
  const fs::path notAFolder = folder_ / "plain";
  std::ofstream(notAFolder) << "keep";
  const std::string target = (notAFolder / "out.csv").string();
  EXPECT_EQ(errorOf([&] { writeFileAtomically(target, "x"); }),
            "cannot write " + target + ": Not a directory");
  EXPECT_EQ(listFolder(folder_), std::vector<std::string>{"plain"});
  EXPECT_EQ(readAll(notAFolder), "keep");
}

TEST_F(AtomicFileTest, FailedRenameRemovesTheTemporaryAndKeepsTheTarget) {
  // The temporary is created and written in the folder, then rename(2) refuses to replace a
  // non-empty folder.
  const fs::path target = folder_ / "states";
  fs::create_directories(target);
  std::ofstream(target / "old.csv") << "old";
  EXPECT_EQ(errorOf([&] { writeFileAtomically(target.string(), "new content"); }),
            "cannot write " + target.string() + ": Is a directory");
  EXPECT_EQ(listFolder(folder_), std::vector<std::string>{"states"});
  EXPECT_EQ(readAll(target / "old.csv"), "old");
}

TEST_F(AtomicFileTest, FullDiskDuringTheWriteKeepsTheOldFile) {
  const fs::path target = folder_ / "compression.csv";
  writeFileAtomically(target.string(), "old\n");

  // Limit the size of any file this process writes, as a full disk would; SIGXFSZ would
  // otherwise kill the test instead of failing the write with EFBIG.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string big(1 << 20, 'x');
  const std::string message = errorOf([&] { writeFileAtomically(target.string(), big); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);

  EXPECT_EQ(message, "cannot write " + target.string() + ": File too large");
  EXPECT_EQ(readAll(target), "old\n");
  EXPECT_EQ(listFolder(folder_), std::vector<std::string>{"compression.csv"});
}

TEST_F(AtomicFileTest, EnsureDirectory) {
  const fs::path nested = folder_ / "a" / "b" / "c";
  ensureDirectory(nested.string());
  EXPECT_TRUE(fs::is_directory(nested));
  ensureDirectory(nested.string());  // already there: fine
  const fs::path file = folder_ / "file";
  std::ofstream(file) << "x";
  EXPECT_EQ(errorOf([&] { ensureDirectory(file.string()); }),
            "cannot create folder " + file.string() + ": it exists and is not a folder");
  const std::string under = (file / "sub").string();
  EXPECT_EQ(errorOf([&] { ensureDirectory(under); }),
            "cannot create folder " + under + ": Not a directory");
}

}  // namespace
}  // namespace claydem::engine
