#include "engine/protocol/run_protocol.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/core/simulation.hpp"
#include "engine/output/atomic_file.hpp"
#include "engine/output/state_files.hpp"
#include "engine/protocol/generation.hpp"
#include "engine/protocol/run_recorder.hpp"
#include "geometry/templates.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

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

bool atRest(const StepStats& st, const SedimentationConfig& sc) {
  return st.everyBodyInteracts && st.meanForceRatio < sc.meanForceRatio &&
         st.maxForceRatio < sc.maxForceRatio && st.maxDisplacement < sc.restStep;
}

std::string levelName(int index, double pressure) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "compression_%02d_%gkPa", index, pressure / kKiloPascal);
  return buffer;
}

SimulationParams simulationParams(const ScenarioConfig& config) {
  SimulationParams p;
  p.medium = config.medium;
  p.interaction = config.interaction;
  p.integrator = config.integrator;
  p.buoyantDensity = config.platelets.buoyantDensity;
  p.inertialDensity = config.platelets.inertialDensity;
  p.wallFriction = config.box.wallFriction;
  return p;
}

std::string jsonNumber(double x) { return std::isfinite(x) ? formatNumber(x) : "null"; }

}  // namespace

RunOutcome runScenario(const ScenarioConfig& config, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const Clock::time_point start = Clock::now();
  RunOutcome outcome;

  // The nine templates of paper 2.4 at the configured area and thickness.
  geometry::TemplateSpec spec;
  spec.area = config.platelets.area;
  spec.thickness = config.platelets.thickness;
  std::vector<geometry::Prism> templates = geometry::paperTemplates(spec);

  GenerationParams gen;
  gen.count = config.platelets.count;
  gen.voidRatio = config.box.initialVoidRatio;
  gen.lateralSize = config.box.lateralSize;
  gen.seed = config.box.seed;
  gen.minGap = config.box.minInitialGap;
  Result<Configuration> cloud = generateAssembly(templates, gen);
  if (!cloud) throw std::runtime_error("generation: " + cloud.error());

  ensureDirectory(options.outDir);
  {
    YAML::Emitter emitter;
    emitter << describeScenario(config);
    writeFileAtomically(options.outDir + "/resolved.yaml", std::string(emitter.c_str()) + "\n");
  }
  writeFileAtomically(options.outDir + "/templates.json", templatesJson(templates));

  Simulation sim(templates, std::move(cloud).value(), simulationParams(config));
  RunRecorder recorder(options.outDir, config.output.states, config.output.paraview);
  Progress progress(options.progress, config.output.logInterval);
  const double eInitial = voidRatio(sim.library().prisms(), sim.configuration());
  {
    std::ostringstream msg;
    msg << "claydem: " << config.name << ": " << sim.configuration().size() << " platelets, box "
        << sim.box().size().transpose() / units::kMicrometre << " um, e = " << eInitial
        << ", dt = " << sim.timeStep() << " ns, " << omp_get_max_threads() << " threads";
    progress.message(msg.str());
  }
  Record initial = observe(sim, "sedimentation", "initial");
  initial.wallTime = seconds(start);
  recorder.record(sim, initial);

  // Sedimentation (SPEC 10): settle under gravity until at rest.
  const SedimentationConfig& sc = config.sedimentation;
  const Clock::time_point sedStart = Clock::now();
  long long sedSteps = 0;
  for (; sedSteps < sc.maxSteps; ++sedSteps) {
    sim.step();
    const StepStats& st = sim.stats();
    if ((sedSteps + 1) % sc.recordEvery == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "sedimentation_%08lld", sim.stepCount());
      Record r = observe(sim, "sedimentation", name);
      r.wallTime = seconds(start);
      recorder.record(sim, r);
    }
    if ((sedSteps + 1) % sc.checkEvery == 0) {
      const double rate = static_cast<double>(sedSteps + 1) / seconds(sedStart);
      progress.update("sedimentation", sim.stepCount(),
                      voidRatio(sim.library().prisms(), sim.configuration()), 0.0, st.maxForceRatio,
                      rate, static_cast<double>(sc.maxSteps - sedSteps) / rate);
      if (atRest(st, sc)) {
        outcome.settled = true;
        ++sedSteps;
        break;
      }
    }
  }
  const double sedTime = seconds(sedStart);
  Record settled = observe(sim, "sedimentation", "sedimentation");
  settled.converged = outcome.settled;
  settled.wallTime = seconds(start);
  recorder.record(sim, settled);
  outcome.voidRatioAfterSedimentation = settled.bedVoidRatio;
  {
    std::ostringstream msg;
    msg << "sedimentation " << (outcome.settled ? "at rest" : "stopped at max_steps, NOT at rest")
        << " after " << sedSteps << " steps (" << sedTime
        << " s): e of the bed = " << settled.bedVoidRatio << ", C_N = " << settled.coordination.cn
        << ", mean ratio " << settled.meanForceRatio << ", max ratio " << settled.maxForceRatio
        << ", isolated " << sim.stats().isolatedBodies;
    progress.message(msg.str());
  }

  // One-dimensional compression (SPEC 10).
  const CompressionConfig& cc = config.compression;
  const Clock::time_point compStart = Clock::now();
  long long compSteps = 0;
  const double dm = config.interaction.mechanicalGap;
  const double wallCap = config.integrator.nearStepFraction * dm;
  std::vector<std::string> levelJson;
  if (cc.enabled) {
    // The top wall starts just above the bed.
    sim.setTopWall(sim.highestPoint() + dm + config.integrator.freeStep);
    const double area = sim.box().crossSection();
    auto wallStep = [&](double target) {
      const StepStats& st = sim.stats();
      const double pTop = st.wallForce[5] / area;
      if (st.topWallStiffness <= 0) {
        // Not touching yet: approach at most half the remaining gap per step.
        return -std::clamp(0.5 * (st.topWallClearance - dm), wallCap, config.integrator.freeStep);
      }
      // Servo (docs/engine.md): full speed outside a band of servo_gain^-1 * 10 % of the
      // target, proportional inside it.
      const double band = 0.1 * target / cc.servoGain;
      const double error = (target - pTop) / band;
      return -wallCap * std::clamp(error, -1.0, 1.0);
    };

    if (cc.control == CompressionControl::Stress) {
      outcome.levels = static_cast<int>(cc.levels.size());
      for (std::size_t level = 0; level < cc.levels.size(); ++level) {
        const double target = cc.levels[level];
        bool converged = false;
        long long steps = 0;
        const Clock::time_point levelStart = Clock::now();
        for (; steps < cc.maxStepsPerLevel; ++steps) {
          sim.step(steps == 0 ? 0.0 : wallStep(target));
          ++compSteps;
          const StepStats& st = sim.stats();
          if ((steps + 1) % sc.checkEvery == 0) {
            const double pTop = st.wallForce[5] / area;
            const double rate = static_cast<double>(compSteps) / seconds(compStart);
            const double done = static_cast<double>(level) + 0.5;
            const double eta =
                seconds(compStart) / done * (static_cast<double>(cc.levels.size()) - done);
            progress.update(levelName(static_cast<int>(level), target), sim.stepCount(),
                            voidRatio(sim.library().prisms(), sim.configuration()),
                            pTop / kKiloPascal, st.maxForceRatio, rate, eta);
            if (std::abs(pTop - target) < cc.stressTolerance * target &&
                st.meanForceRatio < sc.meanForceRatio && st.maxForceRatio < sc.maxForceRatio &&
                st.maxDisplacement < sc.restStep) {
              converged = true;
              ++steps;
              break;
            }
          }
        }
        Record r = observe(sim, "compression", levelName(static_cast<int>(level), target));
        r.targetPressure = target;
        r.converged = converged;
        r.wallTime = seconds(start);
        recorder.record(sim, r);
        outcome.levelsConverged += converged ? 1 : 0;
        std::ostringstream msg;
        msg << "level " << level + 1 << "/" << cc.levels.size() << " " << target / kKiloPascal
            << " kPa " << (converged ? "in equilibrium" : "NOT converged (max_steps_per_level)")
            << " after " << steps << " steps (" << seconds(levelStart)
            << " s): p_top = " << r.pTop / kKiloPascal << " kPa, e = " << r.voidRatio
            << ", C_N = " << r.coordination.cn << ", I_F = " << r.fabricIndex;
        progress.message(msg.str());
        std::ostringstream js;
        js << "{\"target_kPa\": " << jsonNumber(target / kKiloPascal)
           << ", \"p_kPa\": " << jsonNumber(r.pTop / kKiloPascal)
           << ", \"e\": " << jsonNumber(r.voidRatio)
           << ", \"converged\": " << (converged ? "true" : "false") << ", \"steps\": " << steps
           << "}";
        levelJson.push_back(js.str());
      }
    } else {
      // Strain control: the top wall moves down at a constant rate; a state is recorded every
      // record_strain of vertical strain.
      const double h0 = sim.box().height();
      double nextRecord = cc.recordStrain;
      int index = 0;
      for (;;) {
        const double strain = (h0 - sim.box().height()) / h0;
        const StepStats& st = sim.stats();
        const double pTop = st.wallForce[5] / area;
        if (strain >= cc.finalStrain || (cc.finalStress > 0 && pTop >= cc.finalStress)) break;
        if (compSteps >= cc.maxStepsPerLevel * 100) break;
        sim.step(compSteps == 0 ? 0.0 : -cc.strainPerStep * h0);
        ++compSteps;
        if (strain >= nextRecord) {
          nextRecord += cc.recordStrain;
          char name[64];
          std::snprintf(name, sizeof name, "compression_%03d_strain%.3f", index++, strain);
          Record r = observe(sim, "compression", name);
          r.wallTime = seconds(start);
          recorder.record(sim, r);
        }
        if (compSteps % sc.checkEvery == 0) {
          const double rate = static_cast<double>(compSteps) / seconds(compStart);
          progress.update("compression", sim.stepCount(),
                          voidRatio(sim.library().prisms(), sim.configuration()),
                          pTop / kKiloPascal, st.maxForceRatio, rate,
                          (cc.finalStrain - strain) / (cc.strainPerStep * rate));
        }
      }
    }
  }
  const double compTime = seconds(compStart);

  // summary.json
  std::vector<CurvePoint> curve;
  for (const Record& r : recorder.compression()) {
    curve.push_back({r.targetPressure > 0 ? r.targetPressure : r.pTop, r.voidRatio});
  }
  const long long totalSteps = sim.stepCount();
  const double totalTime = seconds(start);
  std::ostringstream js;
  js << "{\n  \"name\": \"" << config.name << "\",\n"
     << "  \"platelets\": " << sim.configuration().size() << ",\n"
     << "  \"threads\": " << omp_get_max_threads() << ",\n"
     << "  \"concentration_mol_per_L\": " << jsonNumber(sim.medium().concentrationMolPerLitre())
     << ",\n"
     << "  \"e_initial\": " << jsonNumber(eInitial) << ",\n"
     << "  \"e_sedimentation\": " << jsonNumber(outcome.voidRatioAfterSedimentation) << ",\n"
     << "  \"e_sedimentation_definition\": \"bed up to the highest platelet point\",\n"
     << "  \"e_first_level\": "
     << jsonNumber(recorder.compression().empty() ? std::nan("")
                                                  : recorder.compression().front().voidRatio)
     << ",\n"
     << "  \"sedimentation_at_rest\": " << (outcome.settled ? "true" : "false") << ",\n"
     << "  \"sedimentation_steps\": " << sedSteps << ",\n"
     << "  \"sedimentation_wall_time_s\": " << jsonNumber(sedTime) << ",\n"
     << "  \"compression_steps\": " << compSteps << ",\n"
     << "  \"compression_wall_time_s\": " << jsonNumber(compTime) << ",\n"
     << "  \"compression_levels_converged\": " << outcome.levelsConverged << ",\n"
     << "  \"compression_index_Cc\": " << jsonNumber(compressionIndex(curve)) << ",\n"
     << "  \"time_step_s\": " << jsonNumber(sim.timeStep() / units::kSecond) << ",\n"
     << "  \"steps\": " << totalSteps << ",\n"
     << "  \"wall_time_s\": " << jsonNumber(totalTime) << ",\n"
     << "  \"wall_time_per_step_ms\": "
     << jsonNumber(totalSteps > 0 ? 1e3 * totalTime / static_cast<double>(totalSteps) : 0.0)
     << ",\n"
     << "  \"levels\": [";
  for (std::size_t k = 0; k < levelJson.size(); ++k)
    js << (k ? ",\n    " : "\n    ") << levelJson[k];
  js << (levelJson.empty() ? "]\n" : "\n  ]\n") << "}\n";
  recorder.writeSummary(js.str());
  progress.message("claydem: finished in " + std::to_string(totalTime) + " s; outputs in " +
                   options.outDir);
  return outcome;
}

}  // namespace claydem::engine
