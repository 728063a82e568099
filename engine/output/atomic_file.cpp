// Atomic output: write "<path>.tmp.<pid>" in the target's folder with write(2) (looping over
// short writes and EINTR), fsync and close it, then rename(2) it over the target (atomic
// within one file system) and fsync the folder so the rename itself survives a crash.
// Rejected option: writing in place with std::ofstream, which leaves a truncated file when
// the disk fills or the process is killed mid-write; and stdio, whose buffering reports a
// full disk only at fclose and hides which call failed.
#include "engine/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace claydem::engine {
namespace {

// The message is "cannot write PATH: OS error" whichever call failed (open, write, fsync,
// close, rename); `action` is not shown, it documents the call site.
[[noreturn]] void fail(const std::string& path, const char* action, int error) {
  static_cast<void>(action);
  throw OutputError("cannot write " + path + ": " + std::strerror(error));
}

std::string folderOf(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  return folder.empty() ? std::string(".") : folder.string();
}

// Makes a rename in the folder durable. EINVAL: the file system cannot sync folders (then
// there is nothing to make durable beyond what it does anyway).
void syncFolderOf(const std::string& path) {
  const std::string folder = folderOf(path);
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(path, "opening its folder for fsync", errno);
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int error = errno;
    ::close(fd);
    fail(path, "fsync of its folder", error);
  }
  ::close(fd);
}

}  // namespace

std::string temporaryNameFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

bool isTemporaryName(std::string_view name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string_view::npos || at + 5 >= name.size()) return false;
  for (std::size_t k = at + 5; k < name.size(); ++k) {
    if (name[k] < '0' || name[k] > '9') return false;
  }
  return true;
}

std::string writeTemporaryFile(const std::string& path, std::string_view content) {
  const std::string temporary = temporaryNameFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "creating the temporary file", errno);
  // On any failure: keep the first error, close and remove the temporary, leave the target.
  const auto abandon = [&](const char* action, int error, bool open) {
    if (open) ::close(fd);
    ::unlink(temporary.c_str());
    fail(path, action, error);
  };
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write", errno, true);
    }
    if (n == 0) abandon("write", EIO, true);
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) abandon("fsync", errno, true);
  if (::close(fd) != 0) abandon("close", errno, false);
  return temporary;
}

void renameDurably(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const int error = errno;
    ::unlink(from.c_str());
    fail(to, "rename", error);
  }
  syncFolderOf(to);
}

void writeFileAtomically(const std::string& path, std::string_view content) {
  renameDurably(writeTemporaryFile(path, content), path);
}

void ensureDirectory(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::exists(status)) {
    if (!std::filesystem::is_directory(status)) {
      throw OutputError("cannot create folder " + path + ": it exists and is not a folder");
    }
    return;
  }
  std::filesystem::create_directories(path, error);
  if (error) throw OutputError("cannot create folder " + path + ": " + error.message());
}

}  // namespace claydem::engine
