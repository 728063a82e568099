// The protocol as a resumable state machine (docs/checkpoints.md). Every loop below runs one
// step per iteration and ends the iteration at a *step boundary*, where the protocol's
// position (ProtocolState), the recorder and the simulation together hold everything the
// next iteration reads. Checkpoints, in-memory guard snapshots and stop requests are all
// handled there (Run::betweenSteps), so a resumed run re-enters the same loop at the same
// iteration with the same data.
#include "engine/protocol/run_protocol.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "engine/checkpoint/checkpoint.hpp"
#include "engine/checkpoint/checksum.hpp"
#include "engine/core/guards.hpp"
#include "engine/core/rest_criteria.hpp"
#include "engine/core/simulation.hpp"
#include "engine/output/atomic_file.hpp"
#include "engine/output/state_files.hpp"
#include "engine/protocol/generation.hpp"
#include "engine/protocol/run_recorder.hpp"
#include "engine/protocol/top_wall_servo.hpp"
#include "geometry/templates.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

namespace fs = std::filesystem;
using checkpoint::ByteReader;
using checkpoint::ByteWriter;
using checkpoint::CheckpointError;
using Clock = std::chrono::steady_clock;
constexpr double kKiloPascal = 1e3 * units::kPascal;  // 1 kPa in MPa

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Progress: a live line on a terminal, plain periodic log lines otherwise.
class Progress {
 public:
  Progress(bool live, double logInterval) : live_(live), interval_(logInterval) {}
  void update(const std::string& stage, long long step, double e, double pKpa, double ratio,
              double rate, double eta, bool force = false) {
    const double now = seconds(start_);
    const double every = live_ ? 0.5 : interval_;
    if (!force && now - last_ < every) return;
    last_ = now;
    char eta_text[32] = "?";
    if (eta >= 0 && std::isfinite(eta)) std::snprintf(eta_text, sizeof eta_text, "%.0f s", eta);
    std::fprintf(stderr, "%s[%s] step %lld  e=%.4f  p=%.4g kPa  ratio=%.2e  %.0f steps/s  ETA %s%s",
                 live_ ? "\r" : "", stage.c_str(), step, e, pKpa, ratio, rate, eta_text,
                 live_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void message(const std::string& text) {
    std::fprintf(stderr, "%s%s\n", live_ ? "\n" : "", text.c_str());
    std::fflush(stderr);
  }

 private:
  bool live_;
  double interval_;
  Clock::time_point start_ = Clock::now();
  double last_ = -1e9;
};

RestCriteria restCriteria(const ScenarioConfig& config) {
  RestCriteria c;
  c.meanForceRatio = config.rest.meanForceRatio;
  c.maxForceRatio = config.rest.maxForceRatio;
  c.maxStep = config.rest.maxStep;
  c.stressTolerance = config.compression.stressTolerance;
  return c;
}

std::string levelName(int index, double pressure) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "compression_%02d_%gkPa", index, pressure / kKiloPascal);
  return buffer;
}


std::string jsonNumber(double x) { return std::isfinite(x) ? formatNumber(x) : "null"; }

std::string hex64(std::uint64_t v) {
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

enum class Stage : std::uint8_t { Sedimentation = 0, Compression = 1, Finished = 2 };

const char* stageName(Stage s) {
  switch (s) {
    case Stage::Sedimentation:
      return "sedimentation";
    case Stage::Compression:
      return "compression";
    case Stage::Finished:
      return "finished";
  }
  return "unknown";
}

// The protocol's position between two steps. Wall-clock fields hold the seconds of the
// sessions before the current one (a resumed run adds its own).
struct ProtocolState {
  Stage stage = Stage::Sedimentation;
  double eInitial = 0;
  // Sedimentation.
  long long sedSteps = 0;
  bool settled = false;
  bool sedimentationDone = false;  // the stage's loop has ended (its record may be pending)
  double voidRatioAfterSedimentation = 0;
  // Compression.
  bool compressionStarted = false;  // the top wall has been placed above the bed
  double h0 = 0;                    // box height at the start [nm] (strain control)
  long long level = 0;              // stress control: the level being relaxed
  long long levelSteps = 0;         // steps done at that level
  bool levelDone = false;           // its loop has ended (its record is pending)
  bool levelConverged = false;
  long long compSteps = 0;
  // The top wall's stress summed over the current check window (its mean is the stress the
  // rest criteria compare with the target) [MPa], and the steps in it.
  double windowStress = 0;
  long long windowSteps = 0;
  double lastWindowStress = 0;  // the mean over the last complete window [MPa]
  TopWallServoState servo;      // the top wall's follow rate (engine/protocol/top_wall_servo.hpp)
  std::string restFailed;       // the criteria the last check found unmet
  int levelsConverged = 0;
  std::vector<std::string> levelJson;  // summary.json entries of the finished levels
  double nextRecord = 0;               // strain control: strain of the next record
  int strainIndex = 0;
  // Wall-clock seconds of earlier sessions.
  double wallTotal = 0, wallSed = 0, wallComp = 0, wallLevel = 0;

  void save(ByteWriter& out) const {
    out.tag("PROT");
    out.u8(static_cast<std::uint8_t>(stage));
    out.f64(eInitial);
    out.i64(sedSteps);
    out.boolean(settled);
    out.boolean(sedimentationDone);
    out.f64(voidRatioAfterSedimentation);
    out.boolean(compressionStarted);
    out.f64(h0);
    out.i64(level);
    out.i64(levelSteps);
    out.boolean(levelDone);
    out.boolean(levelConverged);
    out.i64(compSteps);
    out.f64(windowStress);
    out.i64(windowSteps);
    out.f64(lastWindowStress);
    out.f64(servo.followRate);
    out.string(restFailed);
    out.i32(levelsConverged);
    out.u64(levelJson.size());
    for (const std::string& s : levelJson) out.string(s);
    out.f64(nextRecord);
    out.i32(strainIndex);
    out.f64(wallTotal);
    out.f64(wallSed);
    out.f64(wallComp);
    out.f64(wallLevel);
  }

  void restore(ByteReader& in) {
    in.tag("PROT");
    const std::uint8_t s = in.u8();
    if (s > 2) in.fail("unknown stage " + std::to_string(s));
    stage = static_cast<Stage>(s);
    eInitial = in.f64();
    sedSteps = in.i64();
    settled = in.boolean();
    sedimentationDone = in.boolean();
    voidRatioAfterSedimentation = in.f64();
    compressionStarted = in.boolean();
    h0 = in.f64();
    level = in.i64();
    levelSteps = in.i64();
    levelDone = in.boolean();
    levelConverged = in.boolean();
    compSteps = in.i64();
    windowStress = in.f64();
    windowSteps = in.i64();
    lastWindowStress = in.f64();
    servo.followRate = in.f64();
    if (!(servo.followRate >= 0)) in.fail("negative top-wall follow rate");
    restFailed = in.string();
    levelsConverged = in.i32();
    levelJson.assign(in.count(8), std::string());
    for (std::string& j : levelJson) j = in.string();
    nextRecord = in.f64();
    strainIndex = in.i32();
    wallTotal = in.f64();
    wallSed = in.f64();
    wallComp = in.f64();
    wallLevel = in.f64();
  }
};

// How a run stops early (caught in Run::execute).
struct StopRun {
  RunEnd end;
  std::string message;
};

class Run {
 public:
  Run(const ScenarioConfig& config, const RunOptions& options)
      : config_(config),
        options_(options),
        dir_(options.outDir),
        progress_(options.progress, config.output.logInterval),
        fingerprint_(scenarioFingerprint(config)) {}

  RunOutcome execute();

 private:
  // Setup.
  std::vector<geometry::Prism> templates() const;
  Configuration initialConfiguration(const std::vector<geometry::Prism>& prisms) const;
  void makeSimulation(Configuration initial, const std::vector<geometry::Prism>& templates);
  void startFresh();
  bool resume();  // false: the run had finished already

  // Stages.
  void sedimentation();
  void compressionStress();
  void compressionStrain();
  void finish();

  // One step with the guards, and the step boundary.
  void step(double topWallStep);
  void betweenSteps();

  // Checkpoints.
  std::string meta(const std::string& reason) const;
  std::string payload() const;
  void takeSnapshot(const std::string& reason);
  void writeSnapshot();
  void checkpointNow(const std::string& reason);
  bool checkpointsOn() const { return config_.checkpoint.enabled; }
  std::string resumeHint() const { return "claydem run --resume " + dir_; }

  // Wall clock.
  double totalWall() const { return state_.wallTotal + seconds(sessionStart_); }
  double sedWall() const {
    return state_.wallSed + (state_.stage == Stage::Sedimentation ? seconds(stageClock_) : 0.0);
  }
  double compWall() const {
    return state_.wallComp + (state_.stage == Stage::Compression ? seconds(stageClock_) : 0.0);
  }
  double levelWall() const { return state_.wallLevel + seconds(levelClock_); }
  ProtocolState stateWithWallTimes() const {
    ProtocolState s = state_;
    s.wallTotal = totalWall();
    s.wallSed = sedWall();
    s.wallComp = compWall();
    s.wallLevel = levelWall();
    return s;
  }

  const ScenarioConfig& config_;
  const RunOptions& options_;
  std::string dir_;
  Progress progress_;
  std::uint64_t fingerprint_;
  ProtocolState state_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<RunRecorder> recorder_;

  // Session-local (never saved: they do not change the results).
  Clock::time_point sessionStart_ = Clock::now();
  Clock::time_point stageClock_ = Clock::now();
  Clock::time_point levelClock_ = Clock::now();
  Clock::time_point lastCheckpointClock_ = Clock::now();
  long long lastCheckpointStep_ = 0;
  long long sessionSteps_ = 0;
  // The last state at which the guards passed, as checkpoint meta and payload; written as
  // the checkpoint when a guard trips unless it is already the latest on disk.
  std::string snapshotMeta_, snapshotPayload_;
  long long snapshotStep_ = -1, writtenStep_ = -1;
  bool writtenIsSnapshot_ = false;
};

std::vector<geometry::Prism> Run::templates() const { return plateletTemplates(config_.platelets); }

void Run::makeSimulation(Configuration initial, const std::vector<geometry::Prism>& templates) {
  sim_ = std::make_unique<Simulation>(templates, std::move(initial), simulationParams(config_));
  recorder_ = std::make_unique<RunRecorder>(dir_, config_.output.states, config_.output.paraview);
}

// The platelets to start from: the state of box.initial_state (SPEC 12, checked when the
// scenario was loaded), or a generated cloud.
Configuration Run::initialConfiguration(const std::vector<geometry::Prism>& prisms) const {
  if (!config_.box.initialState.empty()) {
    Result<Configuration> state = readStateFile(config_.box.initialState);
    if (!state) throw std::runtime_error("box.initial_state: " + state.error());
    return std::move(state).value();
  }
  GenerationParams gen;
  gen.count = config_.platelets.count;
  gen.voidRatio = config_.box.initialVoidRatio;
  gen.lateralSize = config_.box.lateralSize;
  gen.seed = config_.box.seed;
  gen.minGap = config_.box.minInitialGap;
  gen.periodic = config_.box.periodic;
  gen.templateWeights = templateWeights(config_.platelets);
  Result<Configuration> cloud = generateAssembly(prisms, gen);
  if (!cloud) throw std::runtime_error("generation: " + cloud.error());
  return std::move(cloud).value();
}

void Run::startFresh() {
  const std::vector<geometry::Prism> prisms = templates();
  Configuration start = initialConfiguration(prisms);

  ensureDirectory(dir_);
  // A fresh run in a folder that held another one (--force): its checkpoints and summary
  // must not survive, or a later --resume would continue the old run.
  for (const char* name : {checkpoint::kLatestName, checkpoint::kPreviousName, "summary.json"}) {
    std::error_code ec;
    fs::remove(dir_ + "/" + name, ec);
    if (ec) throw OutputError("cannot remove " + dir_ + "/" + name + ": " + ec.message());
  }
  {
    YAML::Emitter emitter;
    emitter << describeScenario(config_);
    writeFileAtomically(dir_ + "/resolved.yaml", std::string(emitter.c_str()) + "\n");
  }
  writeFileAtomically(dir_ + "/templates.json", templatesJson(prisms));
  makeSimulation(std::move(start), prisms);
  std::ostringstream msg;
  msg << "claydem: " << config_.name << ": " << sim_->configuration().size() << " platelets, box "
      << sim_->box().size().transpose() / units::kMicrometre
      << " um, e = " << voidRatio(sim_->library().prisms(), sim_->configuration())
      << ", dt = " << sim_->timeStep() << " ns, " << omp_get_max_threads() << " threads";
  progress_.message(msg.str());

  state_.eInitial = voidRatio(sim_->library().prisms(), sim_->configuration());
  Record initial = observe(*sim_, "sedimentation", "initial");
  initial.wallTime = totalWall();
  recorder_->record(*sim_, initial);
  stageClock_ = Clock::now();
  if (checkpointsOn()) checkpointNow("start");
}

// A checkpoint that cannot be read, with what to do about it.
[[noreturn]] void refuse(const std::string& what, const std::string& dir) {
  const std::string previous = dir + "/" + checkpoint::kPreviousName;
  std::string hint;
  try {
    const checkpoint::CheckpointData prev = checkpoint::readCheckpoint(previous);
    hint = "\nthe previous checkpoint " + previous + " is valid (stage " +
           checkpoint::metaValue(prev.meta, "stage").value_or("?") + ", step " +
           checkpoint::metaValue(prev.meta, "step").value_or("?") +
           "); resume from it with: claydem run --resume " + dir + " --checkpoint " + previous;
  } catch (const CheckpointError&) {
    hint = "\nno valid previous checkpoint (" + previous +
           "); the run cannot be resumed, start it again with --force";
  }
  throw CheckpointError(what + hint + "\nnothing was changed in " + dir);
}

bool Run::resume() {
  std::string path = options_.checkpointFile;
  const std::string latest = dir_ + "/" + checkpoint::kLatestName;
  const std::string previous = dir_ + "/" + checkpoint::kPreviousName;
  std::error_code ec;
  if (path.empty()) {
    path = latest;
    if (!fs::exists(latest, ec)) {
      if (fs::exists(previous, ec)) {
        // Only possible on a file system without hard links, if a run died between the two
        // renames of the rotation (checkpoint.cpp).
        progress_.message("claydem: " + latest + " is missing; resuming from " + previous);
        path = previous;
      } else if (fs::exists(dir_ + "/summary.json", ec)) {
        return false;  // finished, with checkpoints off
      } else {
        throw CheckpointError(dir_ + " holds no checkpoint (" + latest +
                              "): nothing to resume; start the run again with --force");
      }
    }
  }
  checkpoint::CheckpointData data;
  try {
    data = checkpoint::readCheckpoint(path);
  } catch (const CheckpointError& e) {
    if (path == latest) refuse(std::string("cannot resume: ") + e.what(), dir_);
    throw CheckpointError(std::string("cannot resume: ") + e.what() + "\nnothing was changed in " +
                          dir_);
  }
  const std::string stored = checkpoint::metaValue(data.meta, "fingerprint").value_or("?");
  if (stored != hex64(fingerprint_)) {
    throw CheckpointError("cannot resume: " + path + " belongs to another scenario (fingerprint " +
                          stored + ", this scenario's " + hex64(fingerprint_) +
                          "); resume with the run's own scenario: claydem run --resume " + dir_ +
                          " (reads " + dir_ + "/resolved.yaml)\nnothing was changed in " + dir_);
  }
  if (fs::exists(dir_ + "/summary.json", ec) ||
      checkpoint::metaValue(data.meta, "stage") == std::string("finished")) {
    return false;
  }

  // The state: protocol, recorder, simulation (a Simulation built from the same templates and
  // parameters, its dynamic state replaced by the checkpoint's).
  ByteReader in(data.payload, path);
  in.tag("CLAY");
  if (in.u64() != fingerprint_) in.fail("the payload's fingerprint differs from the header's");
  ProtocolState restored;
  restored.restore(in);
  const std::vector<geometry::Prism> prisms = templates();
  auto sim = std::make_unique<Simulation>(prisms, Configuration{}, simulationParams(config_));
  auto recorder =
      std::make_unique<RunRecorder>(dir_, config_.output.states, config_.output.paraview);
  recorder->restore(in);
  sim->restoreState(in);
  in.expectEnd();
  state_ = std::move(restored);
  sim_ = std::move(sim);
  recorder_ = std::move(recorder);

  // A corrupt latest checkpoint (when resuming from another file) is moved aside rather than
  // rotated into checkpoint.prev.bin, where it would replace a valid one.
  if (path != latest && fs::exists(latest, ec)) {
    bool valid = true;
    try {
      checkpoint::readCheckpoint(latest);
    } catch (const CheckpointError&) {
      valid = false;
    }
    if (!valid) {
      const std::string aside = dir_ + "/checkpoint.corrupt.bin";
      if (std::rename(latest.c_str(), aside.c_str()) != 0) {
        throw OutputError("cannot rename " + latest + " to " + aside);
      }
      progress_.message("claydem: moved the corrupt " + latest + " to " + aside);
    }
  }
  // Temporary files of a run killed while writing ("NAME.tmp.PID").
  for (const std::string& folder : {dir_, dir_ + "/states"}) {
    if (!fs::is_directory(folder, ec)) continue;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (entry.is_regular_file(ec) && isTemporaryName(entry.path().filename().string()))
        fs::remove(entry.path(), ec);
    }
  }

  snapshotMeta_ = data.meta;
  snapshotPayload_ = data.payload;
  snapshotStep_ = sim_->stepCount();
  writtenStep_ = path == latest ? snapshotStep_ : -1;
  writtenIsSnapshot_ = path == latest;
  lastCheckpointStep_ = sim_->stepCount();
  std::ostringstream msg;
  msg << "claydem: " << config_.name << ": resumed from " << path << " at step "
      << sim_->stepCount() << " (" << checkpoint::metaValue(data.meta, "stage").value_or("?")
      << ", " << checkpoint::metaValue(data.meta, "level").value_or("-") << "), "
      << sim_->configuration().size() << " platelets, " << omp_get_max_threads() << " threads";
  progress_.message(msg.str());
  return true;
}

void Run::step(double topWallStep) {
  sim_->step(topWallStep);
  ++sessionSteps_;
  if (!config_.guards.enabled) return;
  const std::optional<GuardViolation> violation = checkGuards(*sim_, config_.guards);
  if (!violation) return;
  std::string message = "guard: " + violation->message;
  if (checkpointsOn() && snapshotStep_ >= 0) {
    writeSnapshot();
    message += "\nthe last good state (step " + std::to_string(snapshotStep_) +
               ", the guards passed) is the checkpoint " + dir_ + "/" + checkpoint::kLatestName +
               "; the records written so far are valid. Resuming with the same scenario "
               "repeats the violation; to go on anyway, relax its guards: section (not part of "
               "the scenario's fingerprint) and run: claydem run SCENARIO.yaml --out " +
               dir_ + " --resume";
  }
  throw StopRun{RunEnd::GuardViolation, message};
}

void Run::betweenSteps() {
  if (options_.stopRequested != nullptr && *options_.stopRequested != 0) {
    if (checkpointsOn()) {
      checkpointNow("interrupted");
      throw StopRun{RunEnd::Interrupted,
                    "interrupted at step " + std::to_string(sim_->stepCount()) + " (" +
                        stageName(state_.stage) + "); checkpoint written to " + dir_ + "/" +
                        checkpoint::kLatestName + "; resume with: " + resumeHint()};
    }
    throw StopRun{RunEnd::Interrupted, "interrupted at step " + std::to_string(sim_->stepCount()) +
                                           "; checkpoints are off (checkpoint: none), so the run "
                                           "cannot be resumed"};
  }
  if (!checkpointsOn()) return;
  const CheckpointConfig& cc = config_.checkpoint;
  const long long steps = sim_->stepCount();
  const bool byStep = cc.everySteps > 0 && steps - lastCheckpointStep_ >= cc.everySteps;
  const bool byTime = cc.everyWallTime > 0 && seconds(lastCheckpointClock_) >= cc.everyWallTime;
  if (byStep || byTime) {
    checkpointNow("periodic");
    return;
  }
  if (config_.guards.enabled && steps % config_.rest.checkEvery == 0) {
    takeSnapshot("last good state");
  }
}

std::string Run::meta(const std::string& reason) const {
  std::ostringstream m;
  m << "claydem checkpoint\n"
    << "scenario: " << config_.name << "\n"
    << "fingerprint: " << hex64(fingerprint_) << "\n"
    << "stage: " << stageName(state_.stage) << "\n";
  const CompressionConfig& cc = config_.compression;
  if (state_.stage == Stage::Compression && cc.control == CompressionControl::Stress) {
    const long long n = static_cast<long long>(cc.levels.size());
    if (state_.level < n) {
      m << "level: " << state_.level + 1 << " of " << n << " ("
        << formatNumber(cc.levels[static_cast<std::size_t>(state_.level)] / kKiloPascal)
        << " kPa), step " << state_.levelSteps << " of the level\n";
    } else {
      m << "level: all " << n << " done\n";
    }
  } else if (state_.stage == Stage::Compression) {
    m << "level: strain control, " << state_.compSteps << " steps\n";
  } else if (state_.stage == Stage::Sedimentation) {
    m << "level: -, step " << state_.sedSteps << " of sedimentation\n";
  } else {
    m << "level: -\n";
  }
  m << "step: " << sim_->stepCount() << "\n"
    << "reason: " << reason << "\n";
  return m.str();
}

std::string Run::payload() const {
  ByteWriter out;
  out.reserve(snapshotPayload_.size() + snapshotPayload_.size() / 8);  // one allocation
  out.tag("CLAY");
  out.u64(fingerprint_);
  stateWithWallTimes().save(out);
  recorder_->save(out);
  sim_->saveState(out);
  return out.take();
}

void Run::takeSnapshot(const std::string& reason) {
  snapshotMeta_ = meta(reason);
  snapshotPayload_ = payload();
  snapshotStep_ = sim_->stepCount();
  writtenIsSnapshot_ = false;
}

void Run::writeSnapshot() {
  if (writtenIsSnapshot_ && writtenStep_ == snapshotStep_) return;
  checkpoint::writeCheckpoint(dir_, snapshotMeta_ + "written: " + utcNow() + "\n",
                              snapshotPayload_);
  writtenStep_ = snapshotStep_;
  writtenIsSnapshot_ = true;
}

void Run::checkpointNow(const std::string& reason) {
  takeSnapshot(reason);
  writeSnapshot();
  lastCheckpointStep_ = sim_->stepCount();
  lastCheckpointClock_ = Clock::now();
}

void Run::sedimentation() {
  // Settle under gravity until at rest (SPEC 10): the stage ends at the first check that
  // meets the rest criteria; max_steps is a safety net, and a stage that reaches it says so.
  const SedimentationConfig& sc = config_.sedimentation;
  const RestCriteria criteria = restCriteria(config_);
  const int checkEvery = config_.rest.checkEvery;
  const Clock::time_point sessionStart = Clock::now();
  const long long firstStep = state_.sedSteps;
  if (!sc.enabled && !state_.sedimentationDone) {
    // No step at all: the stage's record is the initial state, not checked for rest.
    state_.sedimentationDone = true;
    state_.restFailed = "not run (sedimentation.enabled: false)";
  }
  while (!state_.sedimentationDone) {
    if (state_.sedSteps >= sc.maxSteps) {
      state_.sedimentationDone = true;
      break;
    }
    step(0.0);
    ++state_.sedSteps;
    const StepStats& st = sim_->stats();
    if (state_.sedSteps % sc.recordEvery == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "sedimentation_%08lld", sim_->stepCount());
      Record r = observe(*sim_, "sedimentation", name);
      r.stageSteps = state_.sedSteps;
      r.wallTime = totalWall();
      recorder_->record(*sim_, r);
    }
    if (state_.sedSteps % checkEvery == 0) {
      const double rate = static_cast<double>(state_.sedSteps - firstStep) / seconds(sessionStart);
      progress_.update("sedimentation", sim_->stepCount(), bedVoidRatio(*sim_), 0.0,
                       st.maxForceRatio, rate,
                       static_cast<double>(sc.maxSteps - state_.sedSteps) / rate);
      const RestVerdict verdict = checkRest(criteria, st);
      state_.restFailed = verdict.failed;
      if (verdict.atRest) {
        state_.settled = true;
        state_.sedimentationDone = true;
      }
    }
    betweenSteps();
  }

  Record settled = observe(*sim_, "sedimentation", "sedimentation");
  settled.converged = state_.settled;
  settled.stageSteps = state_.sedSteps;
  settled.restFailed = state_.settled ? "" : state_.restFailed;
  settled.wallTime = totalWall();
  recorder_->record(*sim_, settled);
  state_.voidRatioAfterSedimentation = settled.bedVoidRatio;
  std::ostringstream msg;
  msg << "sedimentation "
      << (state_.settled ? "at rest"
          : sc.enabled
              ? "stopped at max_steps, NOT at rest (" + state_.restFailed + ")"
              : std::string("skipped (sedimentation.enabled: false), NOT checked for rest"))
      << " after " << state_.sedSteps << " steps (" << sedWall()
      << " s): e of the bed = " << settled.bedVoidRatio << ", C_N = " << settled.coordination.cn
      << ", mean ratio " << settled.meanForceRatio << ", max ratio " << settled.maxForceRatio
      << ", unsupported " << settled.unsupported;
  progress_.message(msg.str());

  state_.wallSed = sedWall();
  state_.stage = Stage::Compression;
  stageClock_ = Clock::now();
  levelClock_ = Clock::now();
  state_.wallLevel = 0;
  if (checkpointsOn()) checkpointNow("end of sedimentation");
}

void Run::compressionStress() {
  const CompressionConfig& cc = config_.compression;
  const RestCriteria criteria = restCriteria(config_);
  const int checkEvery = config_.rest.checkEvery;
  const double dm = config_.interaction.mechanicalGap;
  const double area = sim_->box().crossSection();
  const TopWallServo servo{cc.servoGain,
                           cc.servoIntegralGain,
                           area,
                           dm,
                           config_.integrator.nearStepFraction * dm,
                           config_.integrator.freeStep};
  auto wallStep = [&](double target) {
    const StepStats& st = sim_->stats();
    return topWallStep(servo, state_.servo, target, st.wallForce[Wall::Top] / area,
                       st.topWallStiffness, st.topWallClearance);
  };
  const Clock::time_point sessionStart = Clock::now();
  const long long firstStep = state_.compSteps;
  const std::size_t levels = cc.levels.size();
  while (static_cast<std::size_t>(state_.level) < levels) {
    const std::size_t level = static_cast<std::size_t>(state_.level);
    const double target = cc.levels[level];
    if (!state_.levelDone) {
      if (state_.levelSteps >= cc.maxStepsPerLevel) {
        state_.levelDone = true;
        continue;
      }
      step(state_.levelSteps == 0 ? 0.0 : wallStep(target));
      ++state_.levelSteps;
      ++state_.compSteps;
      const StepStats& st = sim_->stats();
      const double pTop = st.wallForce[Wall::Top] / area;
      state_.windowStress += pTop;
      ++state_.windowSteps;
      if (state_.levelSteps % checkEvery == 0) {
        const double mean = state_.windowStress / static_cast<double>(state_.windowSteps);
        state_.lastWindowStress = mean;
        state_.windowStress = 0;
        state_.windowSteps = 0;
        const double rate =
            static_cast<double>(state_.compSteps - firstStep) / seconds(sessionStart);
        const double done = static_cast<double>(level) + 0.5;
        const double eta = compWall() / done * (static_cast<double>(levels) - done);
        progress_.update(levelName(static_cast<int>(level), target), sim_->stepCount(),
                         voidRatio(sim_->library().prisms(), sim_->configuration()),
                         mean / kKiloPascal, st.maxForceRatio, rate, eta);
        const RestVerdict verdict = checkRest(criteria, st, StressWindow{target, mean});
        state_.restFailed = verdict.failed;
        if (verdict.atRest) {
          state_.levelConverged = true;
          state_.levelDone = true;
        }
      }
      betweenSteps();
      continue;
    }
    const bool converged = state_.levelConverged;
    Record r = observe(*sim_, "compression", levelName(static_cast<int>(level), target));
    r.targetPressure = target;
    r.converged = converged;
    r.pTopWindow = state_.lastWindowStress;
    r.stageSteps = state_.levelSteps;
    r.restFailed = converged ? "" : state_.restFailed;
    r.wallTime = totalWall();
    recorder_->record(*sim_, r);
    state_.levelsConverged += converged ? 1 : 0;
    std::ostringstream msg;
    msg << "level " << level + 1 << "/" << levels << " " << target / kKiloPascal << " kPa "
        << (converged ? "in equilibrium"
                      : "NOT converged at max_steps_per_level (" + state_.restFailed + ")")
        << " after " << state_.levelSteps << " steps (" << levelWall()
        << " s): <p_top> = " << r.pTopWindow / kKiloPascal
        << " kPa, p_bottom = " << r.pBottom / kKiloPascal
        << " kPa, s_zz = " << r.contactStress(2, 2) / kKiloPascal << " kPa, e = " << r.voidRatio
        << ", C_N = " << r.coordination.cn << ", I_F = " << r.fabricIndex;
    progress_.message(msg.str());
    std::ostringstream js;
    js << "{\"target_kPa\": " << jsonNumber(target / kKiloPascal)
       << ", \"p_kPa\": " << jsonNumber(r.pTopWindow / kKiloPascal)
       << ", \"p_bottom_kPa\": " << jsonNumber(r.pBottom / kKiloPascal)
       << ", \"p_contact_kPa\": " << jsonNumber(r.contactStress(2, 2) / kKiloPascal)
       << ", \"e\": " << jsonNumber(r.voidRatio) << ", \"CN\": " << jsonNumber(r.coordination.cn)
       << ", \"IF\": " << jsonNumber(r.fabricIndex)
       << ", \"converged\": " << (converged ? "true" : "false")
       << ", \"steps\": " << state_.levelSteps << ", \"failed\": \"" << r.restFailed << "\"}";
    state_.levelJson.push_back(js.str());
    ++state_.level;
    state_.levelSteps = 0;
    state_.levelDone = false;
    state_.levelConverged = false;
    state_.windowStress = 0;
    state_.windowSteps = 0;
    state_.wallLevel = 0;
    levelClock_ = Clock::now();
    if (checkpointsOn()) checkpointNow("end of level " + std::to_string(level + 1));
  }
}

void Run::compressionStrain() {
  // Strain control: the top wall moves down at a constant rate; a state is recorded every
  // record_strain of vertical strain.
  const CompressionConfig& cc = config_.compression;
  const double area = sim_->box().crossSection();
  const Clock::time_point sessionStart = Clock::now();
  const long long firstStep = state_.compSteps;
  const double h0 = state_.h0;
  for (;;) {
    const double strain = (h0 - sim_->box().height()) / h0;
    const StepStats& st = sim_->stats();
    const double pTop = st.wallForce[Wall::Top] / area;
    if (strain >= cc.finalStrain || (cc.finalStress > 0 && pTop >= cc.finalStress)) break;
    if (state_.compSteps >= cc.maxStepsPerLevel * 100) break;
    step(state_.compSteps == 0 ? 0.0 : -cc.strainPerStep * h0);
    ++state_.compSteps;
    if (strain >= state_.nextRecord) {
      state_.nextRecord += cc.recordStrain;
      char name[64];
      std::snprintf(name, sizeof name, "compression_%03d_strain%.3f", state_.strainIndex++, strain);
      Record r = observe(*sim_, "compression", name);
      r.wallTime = totalWall();
      recorder_->record(*sim_, r);
    }
    if (state_.compSteps % config_.rest.checkEvery == 0) {
      const double rate = static_cast<double>(state_.compSteps - firstStep) / seconds(sessionStart);
      const StepStats& now = sim_->stats();
      progress_.update("compression", sim_->stepCount(),
                       voidRatio(sim_->library().prisms(), sim_->configuration()),
                       now.wallForce[Wall::Top] / area / kKiloPascal, now.maxForceRatio, rate,
                       (cc.finalStrain - strain) / (cc.strainPerStep * rate));
    }
    betweenSteps();
  }
}

void Run::finish() {
  const double compTime = compWall();
  state_.wallComp = compTime;
  // C_c from the levels at rest only: a level that ended at its budget has no result.
  std::vector<CurvePoint> curve;
  for (const Record& r : recorder_->compression()) {
    if (r.converged)
      curve.push_back({r.targetPressure > 0 ? r.targetPressure : r.pTop, r.voidRatio});
  }
  const long long totalSteps = sim_->stepCount();
  const double totalTime = totalWall();
  std::ostringstream js;
  js << "{\n  \"name\": \"" << config_.name << "\",\n"
     << "  \"platelets\": " << sim_->configuration().size() << ",\n"
     << "  \"threads\": " << omp_get_max_threads() << ",\n"
     << "  \"concentration_mol_per_L\": " << jsonNumber(sim_->medium().concentrationMolPerLitre())
     << ",\n"
     << "  \"e_initial\": " << jsonNumber(state_.eInitial) << ",\n"
     << "  \"e_sedimentation\": " << jsonNumber(state_.voidRatioAfterSedimentation) << ",\n"
     << "  \"e_sedimentation_definition\": \"bed up to the highest platelet point\",\n"
     << "  \"e_first_level\": "
     << jsonNumber(recorder_->compression().empty() ? std::nan("")
                                                    : recorder_->compression().front().voidRatio)
     << ",\n"
     << "  \"relaxation\": \"" << toString(config_.integrator.relaxation) << "\",\n"
     << "  \"sedimentation_at_rest\": " << (state_.settled ? "true" : "false") << ",\n"
     << "  \"sedimentation_failed\": \""
     << (recorder_->sedimentation().empty() ? std::string()
                                            : recorder_->sedimentation().back().restFailed)
     << "\",\n"
     << "  \"sedimentation_steps\": " << state_.sedSteps << ",\n"
     << "  \"sedimentation_wall_time_s\": " << jsonNumber(state_.wallSed) << ",\n"
     << "  \"compression_steps\": " << state_.compSteps << ",\n"
     << "  \"compression_wall_time_s\": " << jsonNumber(compTime) << ",\n"
     << "  \"compression_levels\": " << state_.levelJson.size() << ",\n"
     << "  \"compression_levels_converged\": " << state_.levelsConverged << ",\n"
     << "  \"compression_index_Cc\": " << jsonNumber(compressionIndex(curve)) << ",\n"
     << "  \"compression_index_Cc_definition\": \"slope of e vs log10 p over the converged "
        "levels at or above 100 kPa\",\n"
     << "  \"time_step_s\": " << jsonNumber(sim_->timeStep() / units::kSecond) << ",\n"
     << "  \"steps\": " << totalSteps << ",\n"
     << "  \"wall_time_s\": " << jsonNumber(totalTime) << ",\n"
     << "  \"wall_time_per_step_ms\": "
     << jsonNumber(totalSteps > 0 ? 1e3 * totalTime / static_cast<double>(totalSteps) : 0.0)
     << ",\n"
     << "  \"levels\": [";
  for (std::size_t k = 0; k < state_.levelJson.size(); ++k)
    js << (k ? ",\n    " : "\n    ") << state_.levelJson[k];
  js << (state_.levelJson.empty() ? "]\n" : "\n  ]\n") << "}\n";
  recorder_->writeSummary(js.str());
  state_.stage = Stage::Finished;
  stageClock_ = Clock::now();
  if (checkpointsOn()) checkpointNow("finished");
  progress_.message("claydem: finished in " + std::to_string(totalTime) + " s; outputs in " + dir_);
}

RunOutcome Run::execute() {
  RunOutcome outcome;
  if (options_.resume) {
    if (!resume()) {
      outcome.end = RunEnd::AlreadyFinished;
      outcome.message = "claydem: the run in " + dir_ + " has finished already; nothing to do";
      return outcome;
    }
  } else {
    startFresh();
  }
  stageClock_ = Clock::now();
  levelClock_ = Clock::now();
  lastCheckpointClock_ = Clock::now();
  if (config_.guards.enabled && checkpointsOn() && snapshotStep_ < 0) takeSnapshot("start");
  try {
    if (state_.stage == Stage::Sedimentation) sedimentation();
    const CompressionConfig& cc = config_.compression;
    if (state_.stage == Stage::Compression) {
      if (cc.enabled) {
        if (!state_.compressionStarted) {
          // The top wall starts just above the bed.
          sim_->setTopWall(sim_->highestPoint() + config_.interaction.mechanicalGap +
                           config_.integrator.freeStep);
          state_.compressionStarted = true;
          state_.h0 = sim_->box().height();
          state_.nextRecord = cc.recordStrain;
        }
        if (cc.control == CompressionControl::Stress) {
          compressionStress();
        } else {
          compressionStrain();
        }
      }
      finish();
    }
  } catch (StopRun& stop) {
    outcome.end = stop.end;
    outcome.message = std::move(stop.message);
  }
  outcome.settled = state_.settled;
  outcome.levelsConverged = state_.levelsConverged;
  outcome.levels =
      config_.compression.control == CompressionControl::Stress && config_.compression.enabled
          ? static_cast<int>(config_.compression.levels.size())
          : 0;
  outcome.voidRatioAfterSedimentation = state_.voidRatioAfterSedimentation;
  return outcome;
}

}  // namespace

std::uint64_t scenarioFingerprint(const ScenarioConfig& config) {
  YAML::Node description = describeScenario(config);
  description.remove("checkpoint");
  description.remove("guards");
  if (description["output"]) description["output"].remove("log_interval");
  YAML::Emitter emitter;
  emitter << description;
  return checkpoint::fnv1a64(emitter.c_str());
}

SimulationParams simulationParams(const ScenarioConfig& config) {
  SimulationParams p;
  p.medium = config.medium;
  p.interaction = config.interaction;
  p.integrator = config.integrator;
  p.buoyantDensity = config.platelets.buoyantDensity;
  p.inertialDensity = config.platelets.inertialDensity;
  p.wallFriction = config.box.wallFriction;
  p.periodic = config.box.periodic;
  return p;
}

RunOutcome runScenario(const ScenarioConfig& config, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  Run run(config, options);
  return run.execute();
}

}  // namespace claydem::engine
