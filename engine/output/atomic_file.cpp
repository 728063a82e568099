// Atomic output: write "<path>.tmp.<pid>" in the target's folder, flush and fsync it, then
// rename(2) it over the target (atomic within one file system, which the shared folder
// guarantees). The folder is fsync'ed afterwards so the rename itself survives a crash.
// Rejected option: writing in place with std::ofstream, which leaves a truncated file when
// the disk fills or the process is killed mid-write.
#include "engine/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace claydem::engine {
namespace {

[[noreturn]] void fail(const std::string& path, int error) {
  throw std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

// Best effort: makes the rename durable. A failure here does not undo the write.
void syncFolderOf(const std::string& path) {
  std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) folder = ".";
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view content) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) fail(path, errno);

  // On any failure: keep the first error, close and remove the temporary, leave the target.
  const auto abandon = [&](int error) {
    if (file != nullptr) std::fclose(file);
    std::remove(temporary.c_str());
    fail(path, error);
  };
  errno = 0;
  if (!content.empty() && std::fwrite(content.data(), 1, content.size(), file) != content.size()) {
    abandon(errno != 0 ? errno : EIO);
  }
  if (std::fflush(file) != 0) abandon(errno != 0 ? errno : EIO);
  if (::fsync(::fileno(file)) != 0) abandon(errno);
  const int closed = std::fclose(file);
  file = nullptr;
  if (closed != 0) abandon(errno != 0 ? errno : EIO);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) abandon(errno);
  syncFolderOf(path);
}

void ensureDirectory(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::exists(status)) {
    if (!std::filesystem::is_directory(status)) {
      throw std::runtime_error("cannot create folder " + path + ": it exists and is not a folder");
    }
    return;
  }
  std::filesystem::create_directories(path, error);
  if (error) {
    throw std::runtime_error("cannot create folder " + path + ": " + error.message());
  }
}

}  // namespace claydem::engine
