#include "tools/cli/sweep_runner.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include "engine/config/yaml_diagnostics.hpp"

namespace claydem::cli {

namespace {

namespace fs = std::filesystem;
namespace sw = engine::sweep;

std::atomic<pid_t> gChildren[kMaxSlots];
volatile std::sig_atomic_t gStop = 0;
static_assert(std::atomic<pid_t>::is_always_lock_free, "the signal handler reads the pids");

// Async-signal-safe: a flag, and kill() of each child.
extern "C" void forwardSignal(int signal) {
  gStop = 1;
  for (auto& child : gChildren) {
    const pid_t pid = child.load(std::memory_order_relaxed);
    if (pid > 0) ::kill(pid, signal);
  }
}

std::mutex gPrintMutex;

void say(const std::string& line) {
  std::lock_guard<std::mutex> lock(gPrintMutex);
  std::fprintf(stderr, "claydem sweep: %s\n", line.c_str());
}

std::string slurmTask() {
  const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  if (job == nullptr || task == nullptr) return {};
  return std::string(job) + "_" + task;
}

// One line on how a finished run ended, from its summary.json.
std::string outcome(const sw::SweepFolder& folder, const std::string& run) {
  YAML::Node s;
  try {
    s = YAML::LoadFile(folder.runDir(run) + "/summary.json");
  } catch (const YAML::Exception&) {
    return "no readable summary.json";
  }
  auto text = [&](const char* key) {
    const YAML::Node n = engine::findKey(s, key);
    return n.IsScalar() ? n.Scalar() : std::string("?");
  };
  std::string line =
      "sedimentation " +
      std::string(text("sedimentation_at_rest") == "true" ? "at rest" : "NOT at rest");
  if (text("compression_levels") != "0" && text("compression_levels") != "?")
    line += ", " + text("compression_levels_converged") + "/" + text("compression_levels") +
            " levels at rest";
  return line;
}

}  // namespace

std::string selfPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("claydem") : self.string();
}

void installSweepSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = forwardSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool sweepStopRequested() { return gStop != 0; }

int runOne(const sw::SweepFolder& folder, const std::string& run, int threads, int slot,
           bool quietLog) {
  const sw::RunStatus before = sw::inspectRun(folder, run, nullptr);
  const std::string runDir = folder.runDir(run);
  std::error_code ec;
  const bool resume = before.state == sw::RunState::Interrupted;
  // A folder without a checkpoint holds nothing to keep (a run stopped before its first one).
  const bool force = !resume && fs::exists(runDir, ec) && !fs::is_empty(runDir, ec);

  const std::string self = selfPath();
  const std::string input = folder.input(run);
  const std::string threadText = std::to_string(threads);
  std::vector<std::string> args = {self,   "run",       input,      "--out",
                                   runDir, "--threads", threadText, "--quiet"};
  if (resume) args.emplace_back("--resume");
  if (force) args.emplace_back("--force");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string logPath = folder.log(run);
  const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) {
    say(run + ": cannot open " + logPath + ": " + std::strerror(errno));
    return 4;
  }
  sw::TaskRecord record;
  record.state = "running";
  record.host = sw::hostName();
  record.slurmJob = slurmTask();
  record.started = sw::utcNow();
  record.attempt = before.attempts + 1;
  record.resumed = resume;
  const std::string banner = "== claydem sweep: run " + run + ", attempt " +
                             std::to_string(record.attempt) + (resume ? ", resumed" : ", fresh") +
                             ", " + record.host + ", " + record.started + " ==\n";
  if (::write(log, banner.data(), banner.size()) < 0) { /* the log is a courtesy */
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    say(run + ": cannot start claydem run: " + std::strerror(errno));
    return 1;
  }
  if (pid == 0) {
    // The child: output to the log, no terminal input, then claydem run.
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::execv(self.c_str(), argv.data());
    _exit(127);
  }
  ::close(log);
  gChildren[slot].store(pid);
  record.pid = pid;
  try {
    sw::writeTaskRecord(folder.task(run), record);
  } catch (const std::exception& e) {
    say(run + ": " + e.what());
  }
  if (!quietLog) {
    say(run + " started (" + std::string(resume ? "resumed from its checkpoint" : "fresh") + ", " +
        threadText + " thread" + (threads == 1 ? "" : "s") + "); log " + logPath);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  gChildren[slot].store(0);
  const int code = WIFEXITED(status)     ? WEXITSTATUS(status)
                   : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                         : 1;
  record.state = "exited";
  record.ended = sw::utcNow();
  record.exitStatus = code;
  record.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    sw::writeTaskRecord(folder.task(run), record);
  } catch (const std::exception& e) {
    say(run + ": " + e.what());
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f s", record.wallSeconds);
  if (code == 0) {
    say(run + " finished in " + seconds + ": " + outcome(folder, run));
  } else if (code == 130) {
    say(run + " stopped after " + seconds + " (checkpoint written; the next sweep resumes it)");
  } else {
    say(run + " FAILED after " + seconds + " with exit status " + std::to_string(code) + "; see " +
        logPath);
  }
  return code;
}

int runLocally(const sw::SweepFolder& folder, const std::vector<std::string>& runs, int jobs,
               int threads, const std::function<void()>& afterEach) {
  std::atomic<std::size_t> next{0};
  std::atomic<int> failures{0};
  std::mutex afterMutex;
  const int workers = std::max(1, std::min<int>(jobs, std::min<int>(kMaxSlots, int(runs.size()))));
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      while (!sweepStopRequested()) {
        const std::size_t i = next.fetch_add(1);
        if (i >= runs.size()) return;
        const int code = runOne(folder, runs[i], threads, w, false);
        if (code != 0 && code != 130) ++failures;
        if (afterEach) {
          std::lock_guard<std::mutex> lock(afterMutex);
          try {
            afterEach();
          } catch (const std::exception& e) {
            say(std::string("after ") + runs[i] + ": " + e.what());
          }
        }
      }
    });
  }
  for (std::thread& t : pool) t.join();
  return failures.load();
}

int capture(const std::vector<std::string>& args, std::string& output, std::string& errors) {
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) return -1;
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    return -1;
  }
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(err[1], STDERR_FILENO);
    ::execvp(argv[0], argv.data());
    const char* message = "cannot run the command\n";
    if (::write(STDERR_FILENO, message, std::strlen(message)) < 0) {
    }
    _exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  // Read both pipes until they close (poll-free: stderr is read after stdout; the commands
  // used here, sbatch and squeue, write little to stderr).
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(out[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) output.append(buffer, static_cast<std::size_t>(n));
  while ((n = ::read(err[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) errors.append(buffer, static_cast<std::size_t>(n));
  ::close(out[0]);
  ::close(err[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status))
    return WEXITSTATUS(status) == 127 && output.empty() ? -1 : WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace claydem::cli
