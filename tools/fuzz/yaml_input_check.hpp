// The property that fuzz_scenario_yaml checks for one input, shared with the regression test
// (tests/unit/engine/fuzz_regression_yaml_test.cpp) so that a saved crash input is replayed
// through exactly the same code.
//
// For any bytes, read as a scenario file (`claydem run`) and as a pair file (`claydem pair`):
//  - the loader returns, and either a configuration or at least one diagnostic (never both,
//    never neither); an exception escaping a loader is itself a failure (the caller does not
//    catch it: libFuzzer and GoogleTest both report it);
//  - an accepted configuration is usable: its medium constructs (physics::Medium throws on
//    out-of-range parameters, so the loader must have rejected them), the pair sweep has
//    platelets and finite angles and gaps;
//  - an accepted scenario round-trips: describeScenario's YAML, loaded again, gives bitwise
//    the same resolved values (the contract of resolved.yaml, scenario_config.hpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/config/pair_config.hpp"
#include "engine/config/scenario_config.hpp"
#include "physics/medium.hpp"

namespace claydem::fuzz {

// Writes `bytes` to `path` (the loaders read files; there is no in-memory entry point).
inline void writeBytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Collects the first field that differs between two resolved scenarios.
class FieldComparison {
 public:
  template <class T>
  void same(const char* field, const T& a, const T& b) {
    if (!mismatch_.empty() || a == b) return;
    std::ostringstream out;
    out.precision(17);
    out << field << ": ";
    print(out, a);
    out << " became ";
    print(out, b);
    mismatch_ = out.str();
  }
  const std::string& mismatch() const { return mismatch_; }

 private:
  template <class T>
  static void print(std::ostream& out, const T& value) {
    if constexpr (std::is_enum_v<T>) {
      out << static_cast<int>(value);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      out << "[";
      for (const double v : value) out << v << " ";
      out << "]";
    } else {
      out << value;
    }
  }
  std::string mismatch_;
};

// Empty if `a` and `b` hold the same resolved values, else the first differing field.
inline std::string compareScenarios(const engine::ScenarioConfig& a,
                                    const engine::ScenarioConfig& b) {
  FieldComparison c;
  c.same("scenario.name", a.name, b.name);
  c.same("platelets.count", a.platelets.count, b.platelets.count);
  c.same("platelets.templates", a.platelets.templates, b.platelets.templates);
  c.same("platelets.area_um2", a.platelets.area, b.platelets.area);
  c.same("platelets.templates (count)", a.platelets.shapes.size(), b.platelets.shapes.size());
  for (std::size_t k = 0; k < a.platelets.shapes.size() && k < b.platelets.shapes.size(); ++k) {
    const auto& sa = a.platelets.shapes[k];
    const auto& sb = b.platelets.shapes[k];
    c.same("platelets.templates[k].thickness", sa.thickness, sb.thickness);
    c.same("platelets.templates[k].weight", sa.weight, sb.weight);
    c.same("platelets.templates[k].polygon (vertices)", sa.polygon.size(), sb.polygon.size());
    for (std::size_t v = 0; v < sa.polygon.size() && v < sb.polygon.size(); ++v) {
      c.same("platelets.templates[k].polygon x", sa.polygon[v].x(), sb.polygon[v].x());
      c.same("platelets.templates[k].polygon y", sa.polygon[v].y(), sb.polygon[v].y());
    }
  }
  c.same("platelets.thickness", a.platelets.thickness, b.platelets.thickness);
  c.same("platelets.buoyant_density", a.platelets.buoyantDensity, b.platelets.buoyantDensity);
  c.same("platelets.inertial_density", a.platelets.inertialDensity, b.platelets.inertialDensity);
  c.same("box.initial_void_ratio", a.box.initialVoidRatio, b.box.initialVoidRatio);
  c.same("box.lateral_size", a.box.lateralSize, b.box.lateralSize);
  c.same("box.seed", a.box.seed, b.box.seed);
  c.same("box.min_initial_gap", a.box.minInitialGap, b.box.minInitialGap);
  c.same("box.wall_friction", a.box.wallFriction, b.box.wallFriction);
  c.same("box.lateral", a.box.periodic, b.box.periodic);
  c.same("box.initial_state", a.box.initialState, b.box.initialState);
  c.same("medium.temperature", a.medium.temperature, b.medium.temperature);
  c.same("medium.concentration", a.medium.ionDensity, b.medium.ionDensity);
  c.same("medium.valence", a.medium.valence, b.medium.valence);
  c.same("medium.relative_permittivity", a.medium.relativePermittivity,
         b.medium.relativePermittivity);
  c.same("medium.surface_potential", a.medium.surfacePotential, b.medium.surfacePotential);
  c.same("medium.hamaker", a.medium.hamaker, b.medium.hamaker);
  c.same("medium.debye_convention", a.medium.debyeConvention, b.medium.debyeConvention);
  const physics::InteractionParams &ia = a.interaction, &ib = b.interaction;
  c.same("interaction.integration", ia.integration, ib.integration);
  c.same("interaction.bands", ia.bands, ib.bands);
  c.same("interaction.cutoff", ia.cutoff, ib.cutoff);
  c.same("interaction.mechanical_gap", ia.mechanicalGap, ib.mechanicalGap);
  c.same("interaction.vdw_switch_angle", ia.vdwSwitchAngle, ib.vdwSwitchAngle);
  c.same("interaction.skip_dl_above", ia.skipDoubleLayerAbove, ib.skipDoubleLayerAbove);
  c.same("interaction.skip_vdw_between[0]", ia.skipVdwFrom, ib.skipVdwFrom);
  c.same("interaction.skip_vdw_between[1]", ia.skipVdwTo, ib.skipVdwTo);
  c.same("interaction.parallel_tolerance", ia.parallelTolerance, ib.parallelTolerance);
  c.same("interaction.dlvo_scale", ia.dlvoScale, ib.dlvoScale);
  c.same("interaction.contact.modulus", ia.contactModulus, ib.contactModulus);
  c.same("interaction.contact.normal_stiffness", ia.normalStiffness, ib.normalStiffness);
  c.same("interaction.contact.stiffness_ratio", ia.stiffnessRatio, ib.stiffnessRatio);
  c.same("interaction.contact.friction", ia.friction, ib.friction);
  c.same("interaction.contact.rolling_friction", ia.rollingFriction, ib.rollingFriction);
  c.same("interaction.contact.radius", ia.contactRadius, ib.contactRadius);
  const engine::IntegratorConfig &ga = a.integrator, &gb = b.integrator;
  c.same("integrator.mode", ga.mode, gb.mode);
  c.same("integrator.relaxation", ga.relaxation, gb.relaxation);
  c.same("integrator.local_damping", ga.localDamping, gb.localDamping);
  c.same("integrator.time_step", ga.timeStep, gb.timeStep);
  c.same("integrator.skin", ga.skin, gb.skin);
  c.same("integrator.free_step", ga.freeStep, gb.freeStep);
  c.same("integrator.near_step_fraction", ga.nearStepFraction, gb.nearStepFraction);
  c.same("integrator.gravity", ga.gravity, gb.gravity);
  c.same("integrator.stiffness_safety", ga.stiffnessSafety, gb.stiffnessSafety);
  c.same("integrator.soft_mode_floor", ga.softModeFloor, gb.softModeFloor);
  const engine::RestConfig &ra = a.rest, &rb = b.rest;
  c.same("rest.mean_force_ratio", ra.meanForceRatio, rb.meanForceRatio);
  c.same("rest.max_force_ratio", ra.maxForceRatio, rb.maxForceRatio);
  c.same("rest.max_step", ra.maxStep, rb.maxStep);
  c.same("rest.check_every", ra.checkEvery, rb.checkEvery);
  const engine::SedimentationConfig &sa = a.sedimentation, &sb = b.sedimentation;
  c.same("sedimentation.enabled", sa.enabled, sb.enabled);
  c.same("sedimentation.max_steps", sa.maxSteps, sb.maxSteps);
  c.same("sedimentation.record_every", sa.recordEvery, sb.recordEvery);
  const engine::CompressionConfig &ca = a.compression, &cb = b.compression;
  c.same("compression.enabled", ca.enabled, cb.enabled);
  c.same("compression.control", ca.control, cb.control);
  c.same("compression.levels", ca.levels, cb.levels);
  c.same("compression.stress_tolerance", ca.stressTolerance, cb.stressTolerance);
  c.same("compression.servo_gain", ca.servoGain, cb.servoGain);
  c.same("compression.servo_integral_gain", ca.servoIntegralGain, cb.servoIntegralGain);
  c.same("compression.max_steps_per_level", ca.maxStepsPerLevel, cb.maxStepsPerLevel);
  c.same("compression.strain_per_step", ca.strainPerStep, cb.strainPerStep);
  c.same("compression.final_strain", ca.finalStrain, cb.finalStrain);
  c.same("compression.record_strain", ca.recordStrain, cb.recordStrain);
  c.same("compression.final_stress", ca.finalStress, cb.finalStress);
  c.same("output.states", a.output.states, b.output.states);
  c.same("output.paraview", a.output.paraview, b.output.paraview);
  c.same("output.log_interval", a.output.logInterval, b.output.logInterval);
  return c.mismatch();
}

// Empty if the medium of an accepted file constructs, else physics::Medium's complaint.
inline std::string mediumProblem(const physics::MediumParams& params) {
  try {
    const physics::Medium medium(params);
    if (!std::isfinite(medium.debyeKappa()) || !(medium.debyeKappa() > 0)) {
      return "accepted medium has a non-finite or non-positive Debye parameter";
    }
  } catch (const std::invalid_argument& error) {
    return std::string("accepted medium is refused by physics::Medium: ") + error.what();
  }
  return {};
}

// Checks one input (see the file comment); `folder` receives the temporary files. Returns an
// empty string if every property holds, else what failed.
inline std::string checkYamlInput(std::string_view bytes, const std::filesystem::path& folder) {
  const std::filesystem::path input = folder / "input.yaml";
  writeBytes(input, bytes);

  // As a scenario file.
  engine::Diagnostics scenarioDiagnostics("input.yaml");
  const std::optional<engine::ScenarioConfig> scenario =
      engine::loadScenarioConfig(input.string(), scenarioDiagnostics);
  if (scenario.has_value() == !scenarioDiagnostics.empty()) {
    return scenario ? "scenario accepted with diagnostics: " + scenarioDiagnostics.format()
                    : "scenario refused without a diagnostic";
  }
  if (scenario) {
    if (std::string problem = mediumProblem(scenario->medium); !problem.empty()) {
      return "scenario: " + problem;
    }
    const std::filesystem::path resolved = folder / "resolved.yaml";
    writeBytes(resolved, YAML::Dump(engine::describeScenario(*scenario)));
    engine::Diagnostics again("resolved.yaml");
    const std::optional<engine::ScenarioConfig> back =
        engine::loadScenarioConfig(resolved.string(), again);
    if (!back) return "describeScenario's output is refused:\n" + again.format();
    if (std::string mismatch = compareScenarios(*scenario, *back); !mismatch.empty()) {
      return "describeScenario does not round-trip: " + mismatch;
    }
  }

  // As a pair file.
  engine::Diagnostics pairDiagnostics("input.yaml");
  const std::optional<engine::PairSweepConfig> pair =
      engine::loadPairConfig(input.string(), pairDiagnostics);
  if (pair.has_value() == !pairDiagnostics.empty()) {
    return pair ? "pair file accepted with diagnostics: " + pairDiagnostics.format()
                : "pair file refused without a diagnostic";
  }
  if (pair) {
    if (!pair->platelet1 || !pair->platelet2) return "pair file accepted without both platelets";
    if (pair->thetas.empty() || pair->gaps.empty()) return "pair file accepted with an empty sweep";
    for (const double theta : pair->thetas) {
      if (!std::isfinite(theta)) return "pair file accepted with a non-finite theta";
    }
    for (const double gap : pair->gaps) {
      if (!std::isfinite(gap)) return "pair file accepted with a non-finite gap";
    }
    if (!std::isfinite(pair->spin1) || !pair->offset.allFinite()) {
      return "pair file accepted with a non-finite spin or offset";
    }
    if (std::string problem = mediumProblem(pair->medium); !problem.empty()) {
      return "pair file: " + problem;
    }
  }
  return {};
}

}  // namespace claydem::fuzz
