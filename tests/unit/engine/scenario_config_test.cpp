// engine/config/scenario_config: the `claydem run` input (SPEC 1, 9-12). Defaults of a
// minimal file, every section read in internal units, every error of a bad file collected
// with its position, key path and nearest-key suggestion, the two forms of
// compression.levels, and the exact round trip of the resolved description.
#include "engine/config/scenario_config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "engine/config/config_sections.hpp"
#include "engine/output/state_files.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

const std::string kFixtures = std::string(CLAYDEM_SOURCE_DIR) + "/tests/support/scenario/";

void expectSame(const ScenarioConfig& a, const ScenarioConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.platelets.count, b.platelets.count);
  EXPECT_EQ(a.platelets.templates, b.platelets.templates);
  ASSERT_EQ(a.platelets.shapes.size(), b.platelets.shapes.size());
  for (std::size_t k = 0; k < a.platelets.shapes.size(); ++k) {
    EXPECT_EQ(a.platelets.shapes[k].polygon, b.platelets.shapes[k].polygon) << "template " << k;
    EXPECT_EQ(a.platelets.shapes[k].thickness, b.platelets.shapes[k].thickness);
    EXPECT_EQ(a.platelets.shapes[k].weight, b.platelets.shapes[k].weight);
  }
  EXPECT_EQ(a.platelets.population, b.platelets.population);
  EXPECT_EQ(a.platelets.area, b.platelets.area);
  EXPECT_EQ(a.platelets.thickness, b.platelets.thickness);
  EXPECT_EQ(a.platelets.buoyantDensity, b.platelets.buoyantDensity);
  EXPECT_EQ(a.platelets.inertialDensity, b.platelets.inertialDensity);
  EXPECT_EQ(a.box.initialVoidRatio, b.box.initialVoidRatio);
  EXPECT_EQ(a.box.lateralSize, b.box.lateralSize);
  EXPECT_EQ(a.box.seed, b.box.seed);
  EXPECT_EQ(a.box.minInitialGap, b.box.minInitialGap);
  EXPECT_EQ(a.box.wallFriction, b.box.wallFriction);
  EXPECT_EQ(a.box.periodic, b.box.periodic);
  EXPECT_EQ(a.box.initialState, b.box.initialState);

  EXPECT_EQ(a.medium.temperature, b.medium.temperature);
  EXPECT_EQ(a.medium.ionDensity, b.medium.ionDensity);
  EXPECT_EQ(a.medium.valence, b.medium.valence);
  EXPECT_EQ(a.medium.relativePermittivity, b.medium.relativePermittivity);
  EXPECT_EQ(a.medium.surfacePotential, b.medium.surfacePotential);
  EXPECT_EQ(a.medium.hamaker, b.medium.hamaker);
  EXPECT_EQ(a.medium.debyeConvention, b.medium.debyeConvention);
  EXPECT_EQ(a.interaction.integration, b.interaction.integration);
  EXPECT_EQ(a.interaction.bands, b.interaction.bands);
  EXPECT_EQ(a.interaction.cutoff, b.interaction.cutoff);
  EXPECT_EQ(a.interaction.mechanicalGap, b.interaction.mechanicalGap);
  EXPECT_EQ(a.interaction.vdwSwitchAngle, b.interaction.vdwSwitchAngle);
  EXPECT_EQ(a.interaction.skipDoubleLayerAbove, b.interaction.skipDoubleLayerAbove);
  EXPECT_EQ(a.interaction.skipVdwFrom, b.interaction.skipVdwFrom);
  EXPECT_EQ(a.interaction.skipVdwTo, b.interaction.skipVdwTo);
  EXPECT_EQ(a.interaction.parallelTolerance, b.interaction.parallelTolerance);
  EXPECT_EQ(a.interaction.dlvoScale, b.interaction.dlvoScale);
  EXPECT_EQ(a.interaction.contactModulus, b.interaction.contactModulus);
  EXPECT_EQ(a.interaction.normalStiffness, b.interaction.normalStiffness);
  EXPECT_EQ(a.interaction.stiffnessRatio, b.interaction.stiffnessRatio);
  EXPECT_EQ(a.interaction.friction, b.interaction.friction);
  EXPECT_EQ(a.interaction.rollingFriction, b.interaction.rollingFriction);
  EXPECT_EQ(a.interaction.contactRadius, b.interaction.contactRadius);

  EXPECT_EQ(a.integrator.mode, b.integrator.mode);
  EXPECT_EQ(a.integrator.localDamping, b.integrator.localDamping);
  EXPECT_EQ(a.integrator.timeStep, b.integrator.timeStep);
  EXPECT_EQ(a.integrator.skin, b.integrator.skin);
  EXPECT_EQ(a.integrator.freeStep, b.integrator.freeStep);
  EXPECT_EQ(a.integrator.nearStepFraction, b.integrator.nearStepFraction);
  EXPECT_EQ(a.integrator.gravity, b.integrator.gravity);
  EXPECT_EQ(a.integrator.stiffnessSafety, b.integrator.stiffnessSafety);
  EXPECT_EQ(a.integrator.relaxation, b.integrator.relaxation);
  EXPECT_EQ(a.rest.meanForceRatio, b.rest.meanForceRatio);
  EXPECT_EQ(a.rest.maxForceRatio, b.rest.maxForceRatio);
  EXPECT_EQ(a.rest.maxStep, b.rest.maxStep);
  EXPECT_EQ(a.rest.checkEvery, b.rest.checkEvery);
  EXPECT_EQ(a.sedimentation.enabled, b.sedimentation.enabled);
  EXPECT_EQ(a.sedimentation.maxSteps, b.sedimentation.maxSteps);
  EXPECT_EQ(a.sedimentation.recordEvery, b.sedimentation.recordEvery);
  EXPECT_EQ(a.compression.control, b.compression.control);
  EXPECT_EQ(a.compression.levels, b.compression.levels);
  EXPECT_EQ(a.compression.stressTolerance, b.compression.stressTolerance);
  EXPECT_EQ(a.compression.servoGain, b.compression.servoGain);
  EXPECT_EQ(a.compression.servoIntegralGain, b.compression.servoIntegralGain);
  EXPECT_EQ(a.compression.maxStepsPerLevel, b.compression.maxStepsPerLevel);
  EXPECT_EQ(a.compression.strainPerStep, b.compression.strainPerStep);
  EXPECT_EQ(a.compression.finalStrain, b.compression.finalStrain);
  EXPECT_EQ(a.compression.recordStrain, b.compression.recordStrain);
  EXPECT_EQ(a.compression.finalStress, b.compression.finalStress);
  EXPECT_EQ(a.compression.enabled, b.compression.enabled);
  EXPECT_EQ(a.output.states, b.output.states);
  EXPECT_EQ(a.output.paraview, b.output.paraview);
  EXPECT_EQ(a.output.logInterval, b.output.logInterval);
}

// Scenario files written into a private temporary folder.
class ScenarioFile : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("claydem_scenario_config_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (folder_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // Loads `text` as s.yaml; `errors` holds the formatted diagnostics.
  std::optional<ScenarioConfig> load(const std::string& text) {
    const std::string path = write("s.yaml", text);
    Diagnostics diagnostics("s.yaml");
    std::optional<ScenarioConfig> config = loadScenarioConfig(path, diagnostics);
    errors = diagnostics.format();
    EXPECT_EQ(config.has_value(), diagnostics.empty());
    return config;
  }

  // Writes the description as resolved.yaml and loads it back.
  ScenarioConfig roundTrip(const ScenarioConfig& config) {
    const std::string path = write("resolved.yaml", YAML::Dump(describeScenario(config)));
    Diagnostics diagnostics("resolved.yaml");
    const std::optional<ScenarioConfig> back = loadScenarioConfig(path, diagnostics);
    EXPECT_TRUE(back.has_value()) << diagnostics.format() << "\n"
                                  << YAML::Dump(describeScenario(config));
    return back.value_or(ScenarioConfig{});
  }

  std::filesystem::path folder_;
  std::string errors;
};

TEST(ScenarioEnums, Names) {
  EXPECT_STREQ(toString(IntegratorMode::QuasiStatic), "quasi_static");
  EXPECT_STREQ(toString(IntegratorMode::Dynamic), "dynamic");
  EXPECT_STREQ(toString(CompressionControl::Stress), "stress");
  EXPECT_STREQ(toString(CompressionControl::Strain), "strain");
}

TEST(CompressionLevels, DefaultIsOneKilopascalToTenMegapascalsFourPerDecade) {
  const std::vector<double> levels = defaultCompressionLevels();
  ASSERT_EQ(levels.size(), 17u);
  for (int k = 0; k <= 16; ++k) {
    EXPECT_NEAR(levels[k], std::pow(10.0, -3.0 + k / 4.0), 1e-15 * levels[k]) << k;
    if (k > 0) {
      EXPECT_GT(levels[k], levels[k - 1]);
    }
  }
  // Exactly the powers of ten at the decade points.
  EXPECT_EQ(levels[0], 1e-3);
  EXPECT_EQ(levels[4], 1e-2);
  EXPECT_EQ(levels[8], 0.1);
  EXPECT_EQ(levels[12], 1.0);
  EXPECT_EQ(levels[16], 10.0);
  EXPECT_EQ(ScenarioConfig{}.compression.levels, levels);
}

TEST(CompressionLevels, OtherRanges) {
  EXPECT_EQ(defaultCompressionLevels(1e-2, 1.0, 1), (std::vector<double>{1e-2, 0.1, 1.0}));
  // `to` off the grid: the last step is shorter.
  EXPECT_EQ(defaultCompressionLevels(1e-3, 5.0, 1), (std::vector<double>{1e-3, 1e-2, 0.1, 1, 5}));
  // A `from` that is not a power of ten: from * 10^(k / perDecade), last snapped to `to`.
  const std::vector<double> levels = defaultCompressionLevels(2e-3, 2.0, 2);
  ASSERT_EQ(levels.size(), 7u);
  EXPECT_EQ(levels[0], 2e-3);
  EXPECT_EQ(levels[2], 2e-3 * 10.0);
  EXPECT_NEAR(levels[3], 2e-3 * std::pow(10.0, 1.5), 1e-15);
  EXPECT_EQ(levels[6], 2.0);
  EXPECT_EQ(defaultCompressionLevels(1.0, 1.0, 4), (std::vector<double>{1.0}));
  EXPECT_TRUE(defaultCompressionLevels(0.0, 1.0, 4).empty());
  EXPECT_TRUE(defaultCompressionLevels(1.0, 0.5, 4).empty());
  EXPECT_TRUE(defaultCompressionLevels(1e-3, 1.0, 0).empty());
}

TEST(ScenarioConfigFile, MinimalFileTakesTheDefaults) {
  Diagnostics diagnostics(kFixtures + "minimal.yaml");
  const std::optional<ScenarioConfig> config =
      loadScenarioConfig(kFixtures + "minimal.yaml", diagnostics);
  ASSERT_TRUE(config.has_value()) << diagnostics.format();
  EXPECT_EQ(config->sourceFile, kFixtures + "minimal.yaml");
  EXPECT_EQ(config->name, "minimal");  // the file's stem
  EXPECT_EQ(config->platelets.count, 50);

  ScenarioConfig expected;
  expected.name = "minimal";
  expected.platelets.count = 50;
  expected.medium = physics::MediumParams::paperTable1(0.16);
  expectSame(*config, expected);

  // The documented values, in internal units (nm, ns, ag, pN, MPa).
  EXPECT_EQ(config->platelets.templates, "paper");
  EXPECT_DOUBLE_EQ(config->platelets.area, 0.64e6);
  EXPECT_EQ(config->platelets.thickness, 40.0);
  EXPECT_DOUBLE_EQ(config->platelets.buoyantDensity, 1650e-6);
  EXPECT_DOUBLE_EQ(config->platelets.inertialDensity, 1650e-6);
  EXPECT_EQ(config->box.initialVoidRatio, 21.0);
  EXPECT_EQ(config->box.lateralSize, 0.0);
  EXPECT_EQ(config->box.seed, 1u);
  EXPECT_EQ(config->box.minInitialGap, 20.0);
  EXPECT_EQ(config->box.wallFriction, 0.0);
  EXPECT_EQ(config->integrator.mode, IntegratorMode::QuasiStatic);
  EXPECT_EQ(config->integrator.localDamping, 0.7);
  EXPECT_EQ(config->integrator.timeStep, 0.0);
  EXPECT_DOUBLE_EQ(config->integrator.gravity, 9.81e-9);
  EXPECT_EQ(config->compression.control, CompressionControl::Stress);
  EXPECT_EQ(config->compression.levels, defaultCompressionLevels());
  EXPECT_TRUE(config->compression.enabled);
  EXPECT_EQ(config->compression.finalStress, 0.0);
  EXPECT_TRUE(config->output.states);
  EXPECT_TRUE(config->output.paraview);
  EXPECT_EQ(config->output.logInterval, 10.0);
}

TEST_F(ScenarioFile, EmptyFileIsThePaperScenario) {
  const std::optional<ScenarioConfig> config = load("# nothing\n");
  ASSERT_TRUE(config.has_value()) << errors;
  ScenarioConfig expected;
  expected.name = "s";
  expected.medium = physics::MediumParams::paperTable1(0.16);
  expectSame(*config, expected);
  EXPECT_EQ(config->platelets.count, 500);
}

TEST(ScenarioConfigFile, EverySectionInInternalUnits) {
  Diagnostics diagnostics(kFixtures + "full.yaml");
  const std::optional<ScenarioConfig> config =
      loadScenarioConfig(kFixtures + "full.yaml", diagnostics);
  ASSERT_TRUE(config.has_value()) << diagnostics.format();
  const ScenarioConfig& c = *config;
  EXPECT_EQ(c.name, "full_test");

  EXPECT_EQ(c.platelets.count, 120);
  EXPECT_EQ(c.platelets.templates, "paper");
  EXPECT_DOUBLE_EQ(c.platelets.area, 0.5e6);  // um^2 -> nm^2
  EXPECT_DOUBLE_EQ(c.platelets.thickness, 50.0);
  EXPECT_DOUBLE_EQ(c.platelets.buoyantDensity, 1650e-6);  // ag/nm^3
  EXPECT_DOUBLE_EQ(c.platelets.inertialDensity, 2650e-6);

  EXPECT_EQ(c.box.initialVoidRatio, 15.5);
  EXPECT_DOUBLE_EQ(c.box.lateralSize, 2400.0);
  EXPECT_EQ(c.box.seed, 42u);
  EXPECT_EQ(c.box.minInitialGap, 10.0);
  EXPECT_EQ(c.box.wallFriction, 0.1);

  EXPECT_DOUBLE_EQ(c.medium.ionDensity, units::ionDensityFromMolPerLitre(0.01));
  EXPECT_DOUBLE_EQ(c.medium.surfacePotential, 0.05);
  EXPECT_EQ(c.medium.temperature, 293.0);  // the rest of the section: defaults
  EXPECT_EQ(c.interaction.integration, physics::Integration::Bands);
  EXPECT_DOUBLE_EQ(c.interaction.normalStiffness, 6e4);  // pN/nm
  EXPECT_EQ(c.interaction.cutoff, 10.0);
  EXPECT_EQ(c.interaction.dlvoScale, 0.5);

  EXPECT_EQ(c.integrator.mode, IntegratorMode::Dynamic);
  EXPECT_EQ(c.integrator.localDamping, 0.0);
  EXPECT_DOUBLE_EQ(c.integrator.timeStep, 5000.0);  // ns
  EXPECT_EQ(c.integrator.skin, 15.0);
  EXPECT_DOUBLE_EQ(c.integrator.freeStep, 2.0);  // bare metres -> nm
  EXPECT_EQ(c.integrator.nearStepFraction, 0.25);
  EXPECT_EQ(c.integrator.gravity, 0.0);
  EXPECT_EQ(c.integrator.stiffnessSafety, 2.0);

  EXPECT_EQ(c.integrator.relaxation, Relaxation::Fire);
  EXPECT_EQ(c.rest.meanForceRatio, 1e-5);
  EXPECT_EQ(c.rest.maxForceRatio, 1e-3);
  EXPECT_DOUBLE_EQ(c.rest.maxStep, 1e-3);  // 1 pm in nm
  EXPECT_EQ(c.rest.checkEvery, 10);
  EXPECT_EQ(c.sedimentation.maxSteps, 1000000);
  EXPECT_EQ(c.sedimentation.recordEvery, 500);

  EXPECT_EQ(c.compression.control, CompressionControl::Strain);
  ASSERT_EQ(c.compression.levels.size(), 3u);
  EXPECT_DOUBLE_EQ(c.compression.levels[0], 0.01);  // MPa
  EXPECT_DOUBLE_EQ(c.compression.levels[1], 0.1);
  EXPECT_EQ(c.compression.levels[2], 1.0);
  EXPECT_EQ(c.compression.stressTolerance, 0.01);
  EXPECT_EQ(c.compression.servoGain, 0.25);
  EXPECT_EQ(c.compression.servoIntegralGain, 0.05);
  EXPECT_EQ(c.compression.maxStepsPerLevel, 5000);
  EXPECT_EQ(c.compression.strainPerStep, 1e-5);
  EXPECT_EQ(c.compression.finalStrain, 0.3);
  EXPECT_EQ(c.compression.recordStrain, 0.02);
  EXPECT_EQ(c.compression.finalStress, 5.0);
  EXPECT_TRUE(c.compression.enabled);

  EXPECT_FALSE(c.output.states);
  EXPECT_FALSE(c.output.paraview);
  EXPECT_EQ(c.output.logInterval, 120.0);  // wall-clock seconds
}

TEST(ScenarioConfigFile, EveryErrorWithPositionPathAndSuggestion) {
  Diagnostics diagnostics("errors.yaml");
  const std::optional<ScenarioConfig> config =
      loadScenarioConfig(kFixtures + "errors.yaml", diagnostics);
  EXPECT_FALSE(config.has_value());
  EXPECT_EQ(
      diagnostics.format(),
      "errors.yaml:30:1: sedimentaton: unknown key 'sedimentaton' (did you mean "
      "'sedimentation'?)\n"
      "errors.yaml:2:3: scenario.nam: unknown key 'nam' (did you mean 'name'?)\n"
      "errors.yaml:7:3: platelets.thicknes: unknown key 'thicknes' (did you mean 'thickness'?)\n"
      "errors.yaml:4:10: platelets.count: must be between 1 and 1000000, got \"0\" (expected an "
      "integer, e.g. \"500\")\n"
      "errors.yaml:5:14: platelets.templates: unknown value \"papr\" (did you mean \"paper\"?) "
      "(expected one of paper)\n"
      "errors.yaml:6:13: platelets.area_um2: expected a bare number, got \"0.64 um^2\"\n"
      "errors.yaml:8:20: platelets.buoyant_density: must be > 0, got \"-1650 kg/m^3\" (expected "
      "a density, e.g. \"2650 kg/m^3\")\n"
      "errors.yaml:10:23: box.initial_void_ratio: must be > 0, got \"0\" (expected a number, "
      "e.g. \"0.5\")\n"
      "errors.yaml:11:17: box.lateral_size: not a number: \"automatic\" (expected a length, "
      "e.g. \"40 nm\")\n"
      "errors.yaml:12:9: box.seed: must be >= 0, got \"-1\" (expected an integer, e.g. \"1\")\n"
      "errors.yaml:14:9: integrator.mode: unknown value \"quasistatic\" (did you mean "
      "\"quasi_static\"?) (expected one of quasi_static, dynamic)\n"
      "errors.yaml:15:18: integrator.local_damping: must be in [0, 1), got \"1\" (expected a "
      "number, e.g. \"0.5\")\n"
      "errors.yaml:16:14: integrator.time_step: must be > 0 or auto, got \"0 s\" (expected a "
      "time, e.g. \"1 ns\", or auto)\n"
      "errors.yaml:17:9: integrator.skin: must be > 0, got \"0 nm\" (expected a length, e.g. "
      "\"40 nm\")\n"
      "errors.yaml:18:14: integrator.free_step: must be > 0, got \"-5 nm\" (expected a length, "
      "e.g. \"40 nm\")\n"
      "errors.yaml:19:23: integrator.near_step_fraction: must be in (0, 1], got \"1.5\" "
      "(expected a number, e.g. \"0.5\")\n"
      "errors.yaml:21:21: rest.mean_force_ratio: must be > 0, got \"0\" (expected a "
      "number, e.g. \"0.5\")\n"
      "errors.yaml:22:16: rest.check_every: must be an integer, got \"2.5\" (expected "
      "an integer, e.g. \"8\")\n"
      "errors.yaml:24:12: compression.control: unknown value \"stres\" (did you mean "
      "\"stress\"?) (expected one of stress, strain)\n"
      "errors.yaml:25:19: compression.levels[1]: must be greater than the previous level "
      "\"1 MPa\", got \"100 kPa\" (expected strictly increasing levels)\n"
      "errors.yaml:25:28: compression.levels[2]: must be > 0, got \"0 kPa\" (expected a "
      "pressure, e.g. \"10 MPa\")\n"
      "errors.yaml:29:3: output.paraviw: unknown key 'paraviw' (did you mean 'paraview'?)\n"
      "errors.yaml:27:11: output.states: must be true or false, got \"yes\" (expected true or "
      "false)\n");
}

TEST_F(ScenarioFile, LevelsAsARange) {
  std::optional<ScenarioConfig> config =
      load("compression:\n  levels: {from: 10 kPa, to: 1 MPa, per_decade: 2}\n");
  ASSERT_TRUE(config.has_value()) << errors;
  const std::vector<double>& levels = config->compression.levels;
  ASSERT_EQ(levels.size(), 5u);
  EXPECT_EQ(levels, defaultCompressionLevels(10 * 1e-3, 1.0, 2));
  EXPECT_DOUBLE_EQ(levels[1], std::pow(10.0, -1.5));
  EXPECT_EQ(levels[2], 0.1);
  EXPECT_EQ(levels[4], 1.0);

  // Omitted bounds take the defaults.
  config = load("compression:\n  levels: {per_decade: 1}\n");
  ASSERT_TRUE(config.has_value()) << errors;
  EXPECT_EQ(config->compression.levels, (std::vector<double>{1e-3, 1e-2, 0.1, 1.0, 10.0}));

  // Bare numbers are pascals (SI).
  config = load("compression:\n  levels: [1000, 2e4, 3 MPa]\n");
  ASSERT_TRUE(config.has_value()) << errors;
  EXPECT_EQ(config->compression.levels, (std::vector<double>{1000 * 1e-6, 2e4 * 1e-6, 3.0}));
}

TEST_F(ScenarioFile, BadLevels) {
  EXPECT_FALSE(load("compression:\n  levels: {from: 1 MPa, to: 1 MPa}\n"));
  EXPECT_EQ(errors,
            "s.yaml:2:29: compression.levels.to: must be greater than from, got from = 1 MPa, "
            "to = 1 MPa (expected a list of increasing pressures, e.g. [10 kPa, 100 kPa, "
            "1 MPa], or {from: 1 kPa, to: 10 MPa, per_decade: 4})\n");
  EXPECT_FALSE(load("compression:\n  levels: {from: 0 kPa, per_decade: 0, step: 2}\n"));
  EXPECT_EQ(errors,
            "s.yaml:2:40: compression.levels.step: unknown key 'step' (expected one of from, to, "
            "per_decade)\n"
            "s.yaml:2:18: compression.levels.from: must be > 0, got \"0 kPa\" (expected a "
            "pressure, e.g. \"10 MPa\")\n"
            "s.yaml:2:37: compression.levels.per_decade: must be between 1 and 1000, got \"0\" "
            "(expected an integer, e.g. \"4\")\n");
  EXPECT_FALSE(load("compression:\n  levels: []\n"));
  EXPECT_EQ(errors,
            "s.yaml:2:11: compression.levels: must not be empty, got a list (expected a list of "
            "increasing pressures, e.g. [10 kPa, 100 kPa, 1 MPa], or {from: 1 kPa, to: 10 MPa, "
            "per_decade: 4})\n");
  EXPECT_FALSE(load("compression:\n  levels: 1 MPa\n"));
  EXPECT_EQ(errors,
            "s.yaml:2:11: compression.levels: must be a list of pressures or a map, got "
            "\"1 MPa\" (expected a list of increasing pressures, e.g. [10 kPa, 100 kPa, 1 MPa], "
            "or {from: 1 kPa, to: 10 MPa, per_decade: 4})\n");
  EXPECT_FALSE(load("compression:\n  levels: [10 kPa, 3 K]\n"));
  EXPECT_EQ(errors,
            "s.yaml:2:20: compression.levels[1]: \"3 K\" is a temperature, expected a pressure, "
            "e.g. \"10 MPa\"\n");
  EXPECT_FALSE(load("compression:\n  levels: {from: 1 Pa, to: 100 GPa, per_decade: 1000}\n"));
  EXPECT_EQ(errors,
            "s.yaml:2:11: compression.levels: gives more than 10000 levels (expected fewer "
            "levels per decade or a narrower range)\n");
}

TEST_F(ScenarioFile, CompressionCanBeSkipped) {
  std::optional<ScenarioConfig> config = load("compression: none\n");
  ASSERT_TRUE(config.has_value()) << errors;
  EXPECT_FALSE(config->compression.enabled);
  config = load("compression: {enabled: false, control: strain}\n");
  ASSERT_TRUE(config.has_value()) << errors;
  EXPECT_FALSE(config->compression.enabled);
  EXPECT_EQ(config->compression.control, CompressionControl::Strain);
  EXPECT_FALSE(load("compression: off\n"));
  EXPECT_EQ(errors,
            "s.yaml:1:14: compression: must be a map of keys or none, got \"off\" (expected "
            "none, or keys enabled, control, levels, ...)\n");
}

TEST_F(ScenarioFile, AutoAndNoneKeywords) {
  std::optional<ScenarioConfig> config = load(
      "box: {lateral_size: auto}\n"
      "integrator: {time_step: auto}\n"
      "compression: {final_stress: none}\n");
  ASSERT_TRUE(config.has_value()) << errors;
  EXPECT_EQ(config->box.lateralSize, 0.0);
  EXPECT_EQ(config->integrator.timeStep, 0.0);
  EXPECT_EQ(config->compression.finalStress, 0.0);
}

TEST_F(ScenarioFile, MoreRangeErrors) {
  EXPECT_FALSE(
      load("scenario: {name: ''}\n"                                                   // 1
           "platelets: {count: 2000000, area_um2: 0, thickness: 0}\n"                 // 2
           "box: {min_initial_gap: -1 nm, wall_friction: -0.5}\n"                     // 3
           "integrator: {gravity: -9.81 m/s^2, stiffness_safety: 0}\n"                // 4
           "sedimentation: {max_steps: 0, record_every: 0}\n"                         // 5
           "compression: {servo_gain: 1.5, final_strain: 1, final_stress: -1 kPa}\n"  // 6
           "output: {log_interval: 0 s}\n"                                            // 7
           "medium: {valence: 0}\n"                                                   // 8
           "rest: {max_step: 0 nm}\n"));                                              // 9
  EXPECT_EQ(
      errors,
      "s.yaml:1:18: scenario.name: must be a non-empty name, got \"\" (expected a name, e.g. "
      "quickstart)\n"
      "s.yaml:2:20: platelets.count: must be between 1 and 1000000, got \"2000000\" (expected "
      "an integer, e.g. \"500\")\n"
      "s.yaml:2:39: platelets.area_um2: must be > 0, got \"0\" (expected a number, e.g. "
      "\"0.5\")\n"
      "s.yaml:2:53: platelets.thickness: must be > 0, got \"0\" (expected a length, e.g. "
      "\"40 nm\")\n"
      "s.yaml:3:24: box.min_initial_gap: must be >= 0, got \"-1 nm\" (expected a length, e.g. "
      "\"40 nm\")\n"
      "s.yaml:3:46: box.wall_friction: must be >= 0, got \"-0.5\" (expected a number, e.g. "
      "\"0.5\")\n"
      "s.yaml:8:19: medium.valence: must be > 0, got \"0\" (expected a number, e.g. \"0.5\")\n"
      "s.yaml:4:23: integrator.gravity: must be >= 0, got \"-9.81 m/s^2\" (expected an "
      "acceleration, e.g. \"9.81 m/s^2\")\n"
      "s.yaml:4:54: integrator.stiffness_safety: must be > 0, got \"0\" (expected a number, "
      "e.g. \"0.5\")\n"
      "s.yaml:9:18: rest.max_step: must be > 0, got \"0 nm\" (expected a length, "
      "e.g. \"40 nm\")\n"
      "s.yaml:5:28: sedimentation.max_steps: must be >= 1, got \"0\" (expected an integer, "
      "e.g. \"400000\")\n"
      "s.yaml:5:45: sedimentation.record_every: must be between 1 and 2147483647, got \"0\" "
      "(expected an integer, e.g. \"2000\")\n"
      "s.yaml:6:27: compression.servo_gain: must be in (0, 1], got \"1.5\" (expected a "
      "number, e.g. \"0.5\")\n"
      "s.yaml:6:46: compression.final_strain: must be in (0, 1), got \"1\" (expected a number, "
      "e.g. \"0.5\")\n"
      "s.yaml:6:63: compression.final_stress: must be >= 0 (0 or none: no stress limit), got "
      "\"-1 kPa\" (expected a pressure, e.g. \"10 MPa\")\n"
      "s.yaml:7:24: output.log_interval: must be > 0, got \"0 s\" (expected a time, e.g. "
      "\"1 ns\")\n");
}

// The servo's integral gain may be 0 (PFC's proportional servo) but not outside [0, 1].
TEST_F(ScenarioFile, ServoIntegralGainIsInTheUnitInterval) {
  const std::optional<ScenarioConfig> zero = load("compression: {servo_integral_gain: 0}\n");
  ASSERT_TRUE(zero.has_value()) << errors;
  EXPECT_EQ(zero->compression.servoIntegralGain, 0.0);
  EXPECT_FALSE(load("compression: {servo_integral_gain: 1.5}\n"));
  EXPECT_EQ(errors,
            "s.yaml:1:36: compression.servo_integral_gain: must be in [0, 1], got \"1.5\" "
            "(expected a number, e.g. \"0.5\")\n");
  EXPECT_FALSE(load("compression: {servo_integral_gain: -0.1}\n"));
}

// dlvo_scale: 0 switches the colloidal forces off (a mechanical-only bed); it cannot be negative.
TEST_F(ScenarioFile, DlvoScaleIsANonNegativeNumber) {
  const std::optional<ScenarioConfig> off = load("interaction: {dlvo_scale: 0}\n");
  ASSERT_TRUE(off.has_value()) << errors;
  EXPECT_EQ(off->interaction.dlvoScale, 0.0);
  EXPECT_EQ(load("medium: {}\n")->interaction.dlvoScale, 1.0);
  EXPECT_FALSE(load("interaction: {dlvo_scale: -1}\n"));
  EXPECT_NE(errors.find("s.yaml:1:27: interaction.dlvo_scale: must be >= 0"), std::string::npos)
      << errors;
}

// colloid_forces: printed (default) or energy_gradient, which needs the exact integrals; an
// unknown word and the band sums are refused at the key.
TEST_F(ScenarioFile, ColloidForcesArePrintedOrTheEnergyGradient) {
  EXPECT_EQ(load("medium: {}\n")->interaction.colloidForces, physics::ColloidForces::Printed);
  const std::optional<ScenarioConfig> energy =
      load("interaction: {colloid_forces: energy_gradient}\n");
  ASSERT_TRUE(energy.has_value()) << errors;
  EXPECT_EQ(energy->interaction.colloidForces, physics::ColloidForces::EnergyGradient);
  EXPECT_FALSE(load("interaction: {colloid_forces: gradient}\n"));
  EXPECT_NE(errors.find("s.yaml:1:31: interaction.colloid_forces:"), std::string::npos) << errors;
  EXPECT_FALSE(load("interaction:\n  integration: bands\n  colloid_forces: energy_gradient\n"));
  EXPECT_NE(errors.find("s.yaml:3:19: interaction.colloid_forces: energy_gradient needs "
                        "integration: exact"),
            std::string::npos)
      << errors;
}

// box.lateral: walls (default) or periodic; a periodic cell narrower than the width rule
// (engine/assembly/configuration.hpp: 4 R_b + 2 cut-off + 4 skin, ~2.2 um for the paper's
// templates) is refused at the key, whether the width is given or automatic (3.8 um here).
TEST_F(ScenarioFile, BoxLateralIsWallsOrPeriodicInACellWideEnough) {
  EXPECT_FALSE(load("box: {}\n")->box.periodic);
  const std::optional<ScenarioConfig> periodic = load("box: {lateral: periodic}\n");
  ASSERT_TRUE(periodic.has_value()) << errors;
  EXPECT_TRUE(periodic->box.periodic);
  expectSame(roundTrip(*periodic), *periodic);
  EXPECT_TRUE(load("box: {lateral: walls, lateral_size: 1 um}\n").has_value()) << errors;
  EXPECT_FALSE(load("box: {lateral: sideways}\n"));
  EXPECT_NE(errors.find("s.yaml:1:16: box.lateral:"), std::string::npos) << errors;
  EXPECT_NE(errors.find("periodic"), std::string::npos) << errors;
  EXPECT_FALSE(load("box: {lateral: periodic, lateral_size: 2 um}\n"));
  EXPECT_NE(errors.find("s.yaml:1:16: box.lateral: periodic needs a cell wider than"),
            std::string::npos)
      << errors;
  EXPECT_NE(errors.find("box.lateral_size is 2 um"), std::string::npos) << errors;
  EXPECT_TRUE(load("box: {lateral: periodic, lateral_size: 2.4 um}\n").has_value()) << errors;
}

// box.initial_state: a state file of SPEC 12, relative to the scenario's folder, checked on
// loading; the count follows it and the resolved scenario keeps the absolute path.
// A state of a periodic run (a platelet crossing a side of the cell) starts a periodic run,
// and is refused for a box with side walls: the platelet would start half inside a wall.
TEST_F(ScenarioFile, APeriodicStateNeedsAPeriodicBox) {
  Configuration state;
  state.box.lower = Vec3::Zero();
  state.box.upper = Vec3(2500, 2500, 3000);
  state.templateIds = {0, 0};
  state.positions = {Vec3(1000, 1000, 300), Vec3(2400, 1000, 300)};  // 2nd: ~370 nm beyond x
  state.orientations = {Quat::Identity(), Quat::Identity()};
  std::filesystem::create_directories(folder_ / "run" / "states");
  write("run/states/p.csv", stateCsv(state));
  EXPECT_TRUE(load("box: {initial_state: run/states/p.csv, lateral: periodic}\n").has_value())
      << errors;
  EXPECT_FALSE(load("box: {initial_state: run/states/p.csv}\n"));
  EXPECT_NE(errors.find("s.yaml:1:22: box.initial_state: "), std::string::npos) << errors;
  EXPECT_NE(errors.find("platelet 1 reaches 3"), std::string::npos) << errors;
  EXPECT_NE(errors.find("a state of a periodic run? Give box.lateral: periodic"), std::string::npos)
      << errors;
  state.positions[1].x() = 2000;  // inside again
  write("run/states/p.csv", stateCsv(state));
  EXPECT_TRUE(load("box: {initial_state: run/states/p.csv}\n").has_value()) << errors;
}

TEST_F(ScenarioFile, InitialStateIsCheckedWhenTheScenarioIsLoaded) {
  Configuration state;
  state.box.lower = Vec3::Zero();
  state.box.upper = Vec3(2500, 2500, 3000);
  for (int k = 0; k < 3; ++k) {
    state.templateIds.push_back(k);
    state.positions.push_back(Vec3(500 + 700 * k, 1000, 300));
    state.orientations.push_back(Quat::Identity());
  }
  std::filesystem::create_directories(folder_ / "run" / "states");
  write("run/states/s.csv", stateCsv(state));

  const std::optional<ScenarioConfig> ok =
      load("box: {initial_state: run/states/s.csv}\nsedimentation: {enabled: false}\n");
  ASSERT_TRUE(ok.has_value()) << errors;
  EXPECT_EQ(ok->platelets.count, 3);
  EXPECT_EQ(ok->box.initialState, (folder_ / "run" / "states" / "s.csv").string());
  EXPECT_FALSE(ok->sedimentation.enabled);
  const ScenarioConfig back = roundTrip(*ok);
  EXPECT_EQ(back.box.initialState, ok->box.initialState);
  EXPECT_EQ(back.platelets.count, 3);
  EXPECT_TRUE(load("box: {initial_state: none}\n")->box.initialState.empty());

  EXPECT_FALSE(load("platelets: {count: 4}\nbox: {initial_state: run/states/s.csv}\n"));
  EXPECT_NE(errors.find("s.yaml:1:20: platelets.count: must be the 3 platelets of "
                        "box.initial_state "),
            std::string::npos)
      << errors;
  EXPECT_FALSE(load("box: {initial_state: run/states/missing.csv}\n"));
  EXPECT_NE(errors.find("s.yaml:1:22: box.initial_state: "), std::string::npos) << errors;
  EXPECT_NE(errors.find("missing.csv: not a readable file"), std::string::npos) << errors;

  // A malformed state names its line; a template the scenario does not have is refused.
  write("run/states/bad.csv", "# box_m: 0 0 0 1e-6 1e-6 1e-6\nid,template\n");
  EXPECT_FALSE(load("box: {initial_state: run/states/bad.csv}\n"));
  EXPECT_NE(errors.find("bad.csv: state CSV line 2: "), std::string::npos) << errors;
  state.templateIds[2] = 9;
  write("run/states/t.csv", stateCsv(state));
  EXPECT_FALSE(load("box: {initial_state: run/states/t.csv}\n"));
  EXPECT_NE(errors.find("platelet 2 has template 9, but the scenario has 9 templates"),
            std::string::npos)
      << errors;

  // The templates.json of the state's run must be this scenario's templates.
  PlateletsConfig thin;
  thin.thickness = 30.0;
  write("run/templates.json", templatesJson(plateletTemplates(thin)));
  EXPECT_FALSE(load("box: {initial_state: run/states/s.csv}\n"));
  EXPECT_NE(errors.find("the state's run has other templates"), std::string::npos) << errors;
  EXPECT_TRUE(load("platelets: {thickness: 30 nm}\nbox: {initial_state: run/states/s.csv}\n"))
      << errors;
}

TEST_F(ScenarioFile, FileThatIsNotAScenario) {
  EXPECT_FALSE(load("[1, 2]\n"));
  EXPECT_EQ(
      errors,
      "s.yaml:1:1: the file must be a map with keys scenario, platelets, box, medium, "
      "interaction, integrator, rest, sedimentation, compression, output, checkpoint, guards, "
      "got a list (expected "
      "a scenario file (docs/input-reference.md))\n");
  EXPECT_FALSE(load("platelets: {count: 5\n"));
  EXPECT_NE(errors.find("s.yaml:2:1: YAML syntax error"), std::string::npos) << errors;
  EXPECT_FALSE(load("platelets: 5\nbox: [1]\npltelets: {}\n"));
  EXPECT_EQ(errors,
            "s.yaml:3:1: pltelets: unknown key 'pltelets' (did you mean 'platelets'?)\n"
            "s.yaml:1:12: platelets: must be a map of keys, got \"5\" (expected keys count, "
            "templates, population, area_um2, thickness, buoyant_density, inertial_density)\n"
            "s.yaml:2:6: box: must be a map of keys, got a list (expected keys "
            "initial_void_ratio, lateral_size, seed, min_initial_gap, wall_friction, lateral, "
            "initial_state)\n");
}

TEST(ScenarioDescription, DefaultsWithUnits) {
  ScenarioConfig config;
  config.name = "quickstart";
  config.medium = physics::MediumParams::paperTable1(0.16);
  const YAML::Node d = describeScenario(config);
  EXPECT_EQ(d["scenario"]["name"].Scalar(), "quickstart");
  EXPECT_EQ(d["platelets"]["count"].Scalar(), "500");
  EXPECT_EQ(d["platelets"]["templates"].Scalar(), "paper");
  EXPECT_EQ(d["platelets"]["area_um2"].Scalar(), "0.64");
  EXPECT_EQ(d["platelets"]["thickness"].Scalar(), "40 nm");
  EXPECT_EQ(d["platelets"]["buoyant_density"].Scalar(), "1650 kg/m^3");
  EXPECT_EQ(d["platelets"]["inertial_density"].Scalar(), "1650 kg/m^3");
  EXPECT_EQ(d["box"]["initial_void_ratio"].Scalar(), "21");
  EXPECT_EQ(d["box"]["lateral_size"].Scalar(), "auto");
  EXPECT_EQ(d["box"]["seed"].Scalar(), "1");
  EXPECT_EQ(d["box"]["min_initial_gap"].Scalar(), "20 nm");
  EXPECT_EQ(d["medium"]["concentration"].Scalar(), "0.16 mol/L");
  EXPECT_EQ(d["interaction"]["cutoff"].Scalar(), "10 nm");
  EXPECT_EQ(d["integrator"]["mode"].Scalar(), "quasi_static");
  EXPECT_EQ(d["integrator"]["time_step"].Scalar(), "auto");
  EXPECT_EQ(d["integrator"]["gravity"].Scalar(), "9.81 m/s^2");
  EXPECT_EQ(d["integrator"]["skin"].Scalar(), "20 nm");
  EXPECT_EQ(d["rest"]["max_step"].Scalar(), "1 pm");
  EXPECT_EQ(d["sedimentation"]["max_steps"].Scalar(), "400000");
  EXPECT_EQ(d["compression"]["control"].Scalar(), "stress");
  EXPECT_EQ(d["compression"]["enabled"].Scalar(), "true");
  EXPECT_EQ(d["compression"]["final_stress"].Scalar(), "none");
  const YAML::Node levels = d["compression"]["levels"];
  ASSERT_TRUE(levels.IsSequence());
  ASSERT_EQ(levels.size(), 17u);
  EXPECT_EQ(levels[0].Scalar(), "1 kPa");
  EXPECT_EQ(levels[4].Scalar(), "10 kPa");
  EXPECT_EQ(levels[8].Scalar(), "100 kPa");
  EXPECT_EQ(levels[16].Scalar(), "10000 kPa");
  EXPECT_EQ(d["output"]["states"].Scalar(), "true");
  EXPECT_EQ(d["output"]["log_interval"].Scalar(), "10 s");
}

TEST(ScenarioDescription, ReadableUnits) {
  ScenarioConfig config;
  config.box.lateralSize = 2400.0;
  config.integrator.timeStep = 5000.0;
  config.compression.finalStress = 0.5;
  config.output.logInterval = 120.0;
  const YAML::Node d = describeScenario(config);
  EXPECT_EQ(d["box"]["lateral_size"].Scalar(), "2.4 um");
  EXPECT_EQ(d["integrator"]["time_step"].Scalar(), "5 us");
  EXPECT_EQ(d["compression"]["final_stress"].Scalar(), "500 kPa");
  EXPECT_EQ(d["output"]["log_interval"].Scalar(), "2 min");
}

TEST_F(ScenarioFile, DescriptionReadsBackToTheDefaults) {
  ScenarioConfig config;
  config.name = "defaults";
  config.medium = physics::MediumParams::paperTable1(0.16);
  expectSame(roundTrip(config), config);
}

TEST_F(ScenarioFile, DescriptionOfAFullFileReadsBack) {
  Diagnostics diagnostics(kFixtures + "full.yaml");
  const std::optional<ScenarioConfig> config =
      loadScenarioConfig(kFixtures + "full.yaml", diagnostics);
  ASSERT_TRUE(config.has_value()) << diagnostics.format();
  expectSame(roundTrip(*config), *config);
}

TEST_F(ScenarioFile, DescriptionReadsBackBitwiseForAwkwardValues) {
  ScenarioConfig config;
  config.name = "awkward name: 1";
  config.platelets.count = 7;
  config.platelets.area = 1.0 / 3.0 * 1e6;
  config.platelets.thickness = 1.0 / 7.0;
  config.platelets.buoyantDensity = 1.234567e-3;
  config.platelets.inertialDensity = 2.0 / 3.0 * 1e-3;
  config.box.initialVoidRatio = 21.0 / 11.0;
  config.box.lateralSize = 1234.5678;
  config.box.seed = 123456789012345ULL;
  config.box.minInitialGap = 0.0;
  config.box.wallFriction = 0.123;
  config.medium.temperature = 287.31;
  config.interaction.cutoff = 1.0 / 3.0;
  config.integrator.mode = IntegratorMode::Dynamic;
  config.integrator.localDamping = 0.0;
  config.integrator.timeStep = 1.0 / 3.0;
  config.integrator.skin = 17.25;
  config.integrator.freeStep = 2.0 / 3.0;
  config.integrator.nearStepFraction = 1.0;
  config.integrator.gravity = 9.80665e-9;
  config.integrator.stiffnessSafety = 1.5;
  config.integrator.relaxation = Relaxation::DensityScaling;
  config.rest.meanForceRatio = 3e-7;
  config.rest.maxForceRatio = 1.0 / 3.0;
  config.rest.maxStep = 1e-5;
  config.rest.checkEvery = 1;
  config.sedimentation.maxSteps = 1234567890123;
  config.sedimentation.recordEvery = 7;
  config.compression.control = CompressionControl::Strain;
  config.compression.levels = defaultCompressionLevels(1.0 / 3.0 * 1e-3, 7.0, 7);
  config.compression.stressTolerance = 0.001;
  config.compression.servoGain = 1.0;
  config.compression.maxStepsPerLevel = 1;
  config.compression.strainPerStep = 1.0 / 3.0 * 1e-6;
  config.compression.finalStrain = 0.45;
  config.compression.recordStrain = 0.005;
  config.compression.finalStress = 1.0 / 3.0;
  config.compression.enabled = false;
  config.output.states = false;
  config.output.paraview = true;
  config.output.logInterval = 0.25;
  expectSame(roundTrip(config), config);
}

}  // namespace
}  // namespace claydem::engine

namespace claydem::engine {
namespace {

// platelets.templates as a list (issue 12): custom convex polygons with thicknesses and draw
// weights, in any length unit; their prisms, their weights, and the exact round trip of
// resolved.yaml (which a resume reads).
TEST_F(ScenarioFile, CustomTemplatesAreReadAndReadBackExactly) {
  const auto config = load(
      "platelets:\n"
      "  count: 10\n"
      "  templates:\n"
      "    - polygon: [[0, 0], [0.3, 0], [0.3, 0.2], [0, 0.2]]\n"
      "      polygon_unit: um\n"
      "      thickness: 20 nm\n"
      "      weight: 3\n"
      "    - {polygon: [[0, 0], [1e-7, 0], [0, 1e-7]], thickness: 0.01 um}\n");
  ASSERT_TRUE(config) << errors;
  EXPECT_EQ(config->platelets.templates, "custom");
  ASSERT_EQ(config->platelets.shapes.size(), 2u);
  EXPECT_EQ(config->platelets.shapes[0].polygon[2], Vec2(300.0, 200.0));
  EXPECT_EQ(config->platelets.shapes[1].polygon[1], Vec2(100.0, 0.0));  // bare numbers: metres
  EXPECT_EQ(templateWeights(config->platelets), (std::vector<double>{3.0, 1.0}));
  const std::vector<geometry::Prism> prisms = plateletTemplates(config->platelets);
  ASSERT_EQ(prisms.size(), 2u);
  EXPECT_NEAR(prisms[0].polygon().area(), 300.0 * 200.0, 1e-9);
  EXPECT_NEAR(prisms[1].polygon().area(), 0.5 * 100.0 * 100.0, 1e-9);
  EXPECT_EQ(prisms[0].thickness(), 20.0);
  EXPECT_EQ(prisms[1].thickness(), 10.0);
  const ScenarioConfig back = roundTrip(*config);
  expectSame(back, *config);
  EXPECT_EQ(templatesJson(plateletTemplates(back.platelets)), templatesJson(prisms));

  // The paper's set keeps its draw (no weights).
  EXPECT_TRUE(templateWeights(PlateletsConfig{}).empty());
}

TEST_F(ScenarioFile, BadCustomTemplatesAreReportedAtTheirLines) {
  const auto config = load(
      "platelets:\n"
      "  area_um2: 0.5\n"
      "  templates:\n"
      "    - {polygon: [[0, 0], [2, 2], [2, 0], [0, 2]], polygon_unit: nm, thickness: 5 nm}\n"
      "    - {polygon: [[0, 0], [2, 0], [0, 2]], polygon_unit: nm, thickness: 0 nm}\n"
      "    - {polygon: [[0, 0], [2, 0], [0, 2]], polygon_unit: nm, thickness: 5 nm, weight: 0}\n"
      "    - {polygon: [[0, 0], [2, 0], [0, 2]], polygon_unit: nm, thickness: 5 nm, wieght: 1}\n"
      "    - [0, 0]\n");
  EXPECT_FALSE(config);
  EXPECT_NE(errors.find("s.yaml:2:13: platelets.area_um2: sizes the paper's templates only"),
            std::string::npos)
      << errors;
  EXPECT_NE(errors.find("s.yaml:4:17: platelets.templates[0].polygon"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("platelets.templates[1].thickness: must be > 0"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("platelets.templates[2].weight: must be a number > 0"), std::string::npos)
      << errors;
  EXPECT_NE(
      errors.find("platelets.templates[3].wieght: unknown key 'wieght' (did you mean 'weight'?)"),
      std::string::npos)
      << errors;
  EXPECT_NE(errors.find("platelets.templates[4]: must be a map"), std::string::npos) << errors;
  load("platelets: {templates: []}\n");
  EXPECT_NE(errors.find("platelets.templates: must list 1 to 1000 templates"), std::string::npos)
      << errors;
  load("platelets: {templates: hexagons}\n");
  EXPECT_NE(errors.find("platelets.templates"), std::string::npos) << errors;
}

}  // namespace
}  // namespace claydem::engine

namespace claydem::engine {
namespace {

// platelets.population (issue 13): the loader draws the templates into the custom shapes
// (weight 1 each), its seed is box.seed unless given, and resolved.yaml writes the population,
// which draws bitwise the same shapes again.
TEST_F(ScenarioFile, PopulationIsDrawnIntoTheShapesAndReadBackBitwise) {
  Diagnostics diagnostics(kFixtures + "population.yaml");
  const std::optional<ScenarioConfig> config =
      loadScenarioConfig(kFixtures + "population.yaml", diagnostics);
  ASSERT_TRUE(config.has_value()) << diagnostics.format();
  const PlateletsConfig& p = config->platelets;
  EXPECT_EQ(p.templates, "custom");
  ASSERT_TRUE(p.population.has_value());
  EXPECT_EQ(p.population->seed, 9u);  // box.seed
  EXPECT_EQ(p.population->shape, geometry::PopulationShape::RandomConvex);
  EXPECT_EQ(p.population->diameter.median, 900.0);
  EXPECT_EQ(p.population->thickness.referenceDiameter, 900.0);
  ASSERT_EQ(p.shapes.size(), 24u);
  EXPECT_EQ(templateWeights(p), std::vector<double>(24, 1.0));
  // Thickness proportional to d (exponent 1): each prism's area is pi d^2 / 4 with
  // d = 0.9 um * t / 40 nm.
  for (const geometry::Prism& prism : plateletTemplates(p)) {
    const double d = 900.0 * prism.thickness() / 40.0;
    EXPECT_NEAR(prism.polygon().area(), std::numbers::pi * d * d / 4, 1e-9 * d * d);
    EXPECT_GE(prism.edgeCount(), 5);
    EXPECT_LE(prism.edgeCount(), 10);
  }

  const std::string resolved = YAML::Dump(describeScenario(*config));
  EXPECT_NE(resolved.find("population:"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("polygon"), std::string::npos) << resolved;
  const ScenarioConfig back = roundTrip(*config);
  expectSame(back, *config);
  EXPECT_EQ(templatesJson(plateletTemplates(back.platelets)), templatesJson(plateletTemplates(p)));
}

TEST_F(ScenarioFile, PopulationSeedFollowsBoxSeedUnlessGiven) {
  const auto shapesOf = [&](const std::string& population, int boxSeed) {
    const auto config = load("platelets:\n  population: " + population +
                             "\nbox: {seed: " + std::to_string(boxSeed) + "}\n");
    EXPECT_TRUE(config) << errors;
    return config ? config->platelets.shapes.front().polygon : std::vector<Vec2>{};
  };
  const std::string lognormal =
      "{diameter: {distribution: lognormal, median: 1 um, sigma_ln: 0.4, min: 0.2 um, "
      "max: 3 um}";
  EXPECT_EQ(shapesOf(lognormal + "}", 3), shapesOf(lognormal + ", seed: 3}", 8));
  EXPECT_NE(shapesOf(lognormal + "}", 3), shapesOf(lognormal + "}", 4));
  EXPECT_EQ(shapesOf(lognormal + ", seed: 5}", 3), shapesOf(lognormal + ", seed: 5}", 4));
}

TEST_F(ScenarioFile, TablePopulationWithFixedThicknessReadsBack) {
  const auto table = load(
      "platelets:\n"
      "  count: 12\n"
      "  population:\n"
      "    diameter: {distribution: table, diameters: [0.2 um, 500 nm, 1e-6, 2 um],\n"
      "               fractions: [1, 3, 4, 2]}\n"
      "    aspect_ratio: 1.2\n"
      "    thickness: 33.3 nm\n"
      "    shape: octagon\n"
      "    templates: 7\n"
      "    seed: 123456789012\n");
  ASSERT_TRUE(table) << errors;
  const geometry::PopulationSpec& spec = *table->platelets.population;
  EXPECT_EQ(spec.diameter.law, geometry::DiameterLaw::Table);
  EXPECT_EQ(spec.diameter.diameters, (std::vector<double>{200.0, 500.0, 1000.0, 2000.0}));
  EXPECT_EQ(spec.diameter.fractions, (std::vector<double>{1, 3, 4, 2}));
  EXPECT_EQ(spec.minAspectRatio, 1.2);
  EXPECT_EQ(spec.maxAspectRatio, 1.2);
  EXPECT_FALSE(spec.thickness.powerLaw);
  EXPECT_EQ(spec.seed, 123456789012u);
  ASSERT_EQ(table->platelets.shapes.size(), 7u);
  for (const TemplateShape& shape : table->platelets.shapes) {
    EXPECT_EQ(shape.thickness, spec.thickness.reference);
    EXPECT_EQ(shape.polygon.size(), 8u);
  }
  expectSame(roundTrip(*table), *table);
}

// Each bad population gives its own file:line:column, key and expectation; the file is refused.
TEST_F(ScenarioFile, BadPopulationsAreReportedAtTheirKeys) {
  const std::string head = "platelets:\n  population:\n";
  const std::string lognormal =
      "    diameter: {distribution: lognormal, median: 0.9 um, sigma_ln: 0.5, min: 0.1 um, "
      "max: 4 um}\n";
  const auto expectError = [&](const std::string& body, const std::string& message) {
    EXPECT_FALSE(load(head + body)) << body;
    EXPECT_NE(errors.find(message), std::string::npos) << "got:\n" << errors;
  };
  expectError(
      "    diameter: {distribution: lognormal, median: -0.9 um, sigma_ln: 0.5, min: 0.1 um, "
      "max: 4 um}\n",
      "s.yaml:3:49: platelets.population.diameter.median: must be > 0, got \"-0.9 um\"");
  expectError(
      "    diameter: {distribution: lognormal, median: 0.9 um, sigma_ln: -0.5, min: 0.1 um, "
      "max: 4 um}\n",
      "s.yaml:3:67: platelets.population.diameter.sigma_ln: must be >= 0, got \"-0.5\"");
  expectError(
      "    diameter: {distribution: lognormal, median: 0.9 um, sigma_ln: 0.5, min: 4 um, "
      "max: 0.1 um}\n",
      "s.yaml:3:88: platelets.population.diameter.max: must be >= min, got \"0.1 um\"");
  expectError(
      "    diameter: {distribution: lognormal, median: 0.9 um, sigma_ln: 0.1, min: 3 um, "
      "max: 4 um}\n",
      "s.yaml:3:15: platelets.population.diameter: [min, max] keeps 0 of the log-normal");
  expectError("    diameter: {distribution: lognormal, median: 0.9 um}\n",
              "s.yaml:3:15: platelets.population.diameter.sigma_ln: missing required key");
  expectError("    diameter: {distribution: gaussian}\n",
              "s.yaml:3:30: platelets.population.diameter.distribution: unknown value "
              "\"gaussian\"");
  expectError("    aspect_ratio: [1, 2]\n",
              "s.yaml:3:5: platelets.population.diameter: missing required key 'diameter'");
  expectError(
      "    diameter: {distribution: table, diameters: [0.5 um, 1 um], fractions: [0.5, 0]}\n",
      "s.yaml:3:81: platelets.population.diameter.fractions[1]: must be > 0, got \"0\"");
  expectError(
      "    diameter: {distribution: table, diameters: [0.5 um, 1 um], fractions: [-1, 1]}\n",
      "s.yaml:3:76: platelets.population.diameter.fractions[0]: must be > 0, got \"-1\"");
  expectError("    diameter: {distribution: table, diameters: [1 um, 0.5 um], fractions: [1, 1]}\n",
              "s.yaml:3:55: platelets.population.diameter.diameters[1]: must be larger than the "
              "diameter before");
  expectError("    diameter: {distribution: table, diameters: [1 um], fractions: [1, 1]}\n",
              "platelets.population.diameter.fractions: must have one fraction per diameter");
  expectError("    diameter: {distribution: table, diameters: [1 um], fractions: [1], median: 1}\n",
              "s.yaml:3:72: platelets.population.diameter.median: unknown key 'median'");
  expectError(lognormal + "    aspect_ratio: [0.9, 1.4]\n",
              "s.yaml:4:20: platelets.population.aspect_ratio[0]: must be a number from 1 to 100, "
              "got \"0.9\"");
  expectError(lognormal + "    aspect_ratio: [1.4, 1.2]\n",
              "s.yaml:4:19: platelets.population.aspect_ratio: must have min <= max");
  expectError(lognormal + "    shape: random_convex\n    vertices: [2, 12]\n",
              "s.yaml:5:16: platelets.population.vertices[0]: must be an integer from 3 to 64, "
              "got \"2\"");
  expectError(lognormal + "    shape: random_convex\n    vertices: 65\n",
              "s.yaml:5:15: platelets.population.vertices: must be an integer from 3 to 64");
  expectError(lognormal + "    vertices: [6, 12]\n",
              "s.yaml:4:15: platelets.population.vertices: applies to shape: random_convex only");
  expectError(lognormal + "    shape: hexagon\n",
              "s.yaml:4:12: platelets.population.shape: unknown value \"hexagon\"");
  expectError(lognormal + "    templates: 1001\n",
              "s.yaml:4:16: platelets.population.templates: must be between 1 and 1000");
  expectError(lognormal + "    thickness: {reference_thickness: 40 nm, exponent: 1}\n",
              "s.yaml:4:16: platelets.population.thickness.reference_diameter: missing required "
              "key");
  expectError(lognormal + "    thickness: -4 nm\n",
              "s.yaml:4:16: platelets.population.thickness: must be > 0");
  expectError(lognormal + "    temlates: 4\n",
              "s.yaml:4:5: platelets.population.temlates: unknown key 'temlates' (did you mean "
              "'templates'?)");
  expectError(lognormal + "  templates: paper\n",
              "s.yaml:4:14: platelets.templates: cannot be given with platelets.population");
  expectError(lognormal + "  area_um2: 0.5\n",
              "s.yaml:4:13: platelets.area_um2: cannot be given with platelets.population");
  expectError(lognormal + "  thickness: 40 nm\n",
              "s.yaml:4:14: platelets.thickness: cannot be given with platelets.population");
  expectError("    [1, 2]\n", "s.yaml:3:5: platelets.population: must be a map");
}

}  // namespace
}  // namespace claydem::engine
