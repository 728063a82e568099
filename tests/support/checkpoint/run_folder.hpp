// Helpers of the checkpoint CLI tests: start `claydem` as a child process (so that it can be
// killed or sent a signal at a chosen moment), wait for a file to appear, and compare two
// run folders file by file with exactly the wall-clock fields masked.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/files.hpp"

namespace claydem::testing_support {

namespace fs = std::filesystem;

inline const std::string kCheckpointFixtures =
    std::string(CLAYDEM_SOURCE_DIR) + "/tests/support/checkpoint/";

inline std::string slurp(const fs::path& p) { return readFile(p); }

inline fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("claydem_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Starts `claydem ARGS...` with stdout and stderr appended to `log`. fileSizeLimit > 0 sets
// RLIMIT_FSIZE in the child with SIGXFSZ ignored, so writes beyond it fail with EFBIG (a
// "full disk" that works as root too).
inline pid_t spawnCli(const std::vector<std::string>& args, const fs::path& log,
                      rlim_t fileSizeLimit = 0) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
  }
  if (fileSizeLimit > 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{};
    ::getrlimit(RLIMIT_FSIZE, &limit);
    limit.rlim_cur = fileSizeLimit;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  std::vector<char*> argv;
  static std::string cli = CLAYDEM_CLI_PATH;
  argv.push_back(cli.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(cli.c_str(), argv.data());
  ::_exit(127);
}

// The exit status, or 1000 + the signal that ended the process.
inline int waitFor(pid_t pid) {
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(raw)) return WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) return 1000 + WTERMSIG(raw);
  return -1;
}

inline int runCli(const std::vector<std::string>& args, const fs::path& log) {
  return waitFor(spawnCli(args, log));
}

// True once `file` exists; false if the process ended first or after `timeout`.
inline bool waitForFile(pid_t pid, const fs::path& file, double timeout = 120.0) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    if (fs::exists(file)) return true;
    // Ended? (WNOWAIT: left for waitFor to collect.)
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
        info.si_pid == pid) {
      return fs::exists(file);
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout)
      return false;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

inline std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// The CSV with the wall_time_s column's cells replaced by "*".
inline std::string maskCsv(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  int column = -1;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells = splitCells(line);
    if (header) {
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (cells[k] == "wall_time_s") column = static_cast<int>(k);
    } else if (column >= 0 && column < static_cast<int>(cells.size())) {
      cells[static_cast<std::size_t>(column)] = "*";
    }
    header = false;
    for (std::size_t k = 0; k < cells.size(); ++k) out += (k ? "," : "") + cells[k];
    out += "\n";
  }
  return out;
}

// summary.json with the values of its wall-clock fields ("..._wall_time_s", "wall_time_s",
// "wall_time_per_step_ms") replaced by "*".
inline std::string maskSummary(const std::string& json) {
  std::stringstream in(json);
  std::string line, out;
  while (std::getline(in, line)) {
    const std::size_t key = line.find("wall_time");
    const std::size_t colon = line.find("\": ");
    if (key != std::string::npos && colon != std::string::npos && key < colon) {
      const bool comma = !line.empty() && line.back() == ',';
      line = line.substr(0, colon + 3) + "*" + (comma ? "," : "");
    }
    out += line + "\n";
  }
  return out;
}

// Every file of a run folder (relative path -> content, wall-clock fields masked), without
// the checkpoints (they hold the time they were written).
inline std::map<std::string, std::string> runFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = fs::relative(entry.path(), dir).string();
    if (name.rfind("checkpoint", 0) == 0) continue;
    std::string content = slurp(entry.path());
    if (name == "sedimentation.csv" || name == "compression.csv") content = maskCsv(content);
    if (name == "summary.json") content = maskSummary(content);
    files[name] = content;
  }
  return files;
}

// Every file of `dir` byte for byte, checkpoints included (to check that nothing changed).
inline std::map<std::string, std::string> rawFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).string()] = slurp(entry.path());
  }
  return files;
}

inline void expectSameRun(const fs::path& expected, const fs::path& actual) {
  const auto a = runFiles(expected);
  const auto b = runFiles(actual);
  std::vector<std::string> namesA, namesB;
  for (const auto& [name, content] : a) namesA.push_back(name);
  for (const auto& [name, content] : b) namesB.push_back(name);
  ASSERT_EQ(namesA, namesB) << "the two run folders hold different files";
  for (const auto& [name, content] : a) {
    EXPECT_TRUE(content == b.at(name)) << name << " differs";
  }
}

}  // namespace claydem::testing_support
