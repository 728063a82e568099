// engine/config/config_sections and engine/config/pair_config: the `medium:` and
// `interaction:` sections (defaults, ranges, exact round trip of the description) and the
// `claydem pair` input of SPEC 12 (a complete file in internal units, the {from, to, count}
// ranges, and every error of a bad file collected with its position).
#include "engine/config/pair_config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/config/config_sections.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

using units::kDegree;

const std::string kFixtures = std::string(CLAYDEM_SOURCE_DIR) + "/tests/support/pair/";

void expectSameMedium(const physics::MediumParams& a, const physics::MediumParams& b) {
  EXPECT_EQ(a.temperature, b.temperature);
  EXPECT_EQ(a.ionDensity, b.ionDensity);
  EXPECT_EQ(a.valence, b.valence);
  EXPECT_EQ(a.relativePermittivity, b.relativePermittivity);
  EXPECT_EQ(a.surfacePotential, b.surfacePotential);
  EXPECT_EQ(a.hamaker, b.hamaker);
  EXPECT_EQ(a.debyeConvention, b.debyeConvention);
}

void expectSameInteraction(const physics::InteractionParams& a,
                           const physics::InteractionParams& b) {
  EXPECT_EQ(a.integration, b.integration);
  EXPECT_EQ(a.bands, b.bands);
  EXPECT_EQ(a.cutoff, b.cutoff);
  EXPECT_EQ(a.mechanicalGap, b.mechanicalGap);
  EXPECT_EQ(a.vdwSwitchAngle, b.vdwSwitchAngle);
  EXPECT_EQ(a.skipDoubleLayerAbove, b.skipDoubleLayerAbove);
  EXPECT_EQ(a.skipVdwFrom, b.skipVdwFrom);
  EXPECT_EQ(a.skipVdwTo, b.skipVdwTo);
  EXPECT_EQ(a.parallelTolerance, b.parallelTolerance);
  EXPECT_EQ(a.dlvoScale, b.dlvoScale);
  EXPECT_EQ(a.contactModulus, b.contactModulus);
  EXPECT_EQ(a.normalStiffness, b.normalStiffness);
  EXPECT_EQ(a.stiffnessRatio, b.stiffnessRatio);
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.rollingFriction, b.rollingFriction);
  EXPECT_EQ(a.contactRadius, b.contactRadius);
  EXPECT_EQ(a.contactPoint, b.contactPoint);
}

// Emits the description as text and reads it back, as a run folder's reader would.
physics::MediumParams mediumRoundTrip(const physics::MediumParams& params) {
  Diagnostics diagnostics("resolved.yaml");
  const YAML::Node read = YAML::Load(YAML::Dump(describeMedium(params)));
  const physics::MediumParams back = readMedium(read, "medium", diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << diagnostics.format();
  return back;
}

physics::InteractionParams interactionRoundTrip(const physics::InteractionParams& params) {
  Diagnostics diagnostics("resolved.yaml");
  const YAML::Node read = YAML::Load(YAML::Dump(describeInteraction(params)));
  const physics::InteractionParams back = readInteraction(read, "interaction", diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << diagnostics.format();
  return back;
}

TEST(ConfigSections, AbsentSectionsGiveTheDefaults) {
  Diagnostics diagnostics("in.yaml");
  const YAML::Node root = YAML::Load("medium:\ninteraction: {}\n");
  expectSameMedium(readMedium(findKey(root, "medium"), "medium", diagnostics),
                   physics::MediumParams::paperTable1(0.16));
  expectSameMedium(readMedium(findKey(root, "absent"), "medium", diagnostics),
                   physics::MediumParams::paperTable1(0.16));
  expectSameInteraction(readInteraction(findKey(root, "interaction"), "interaction", diagnostics),
                        physics::InteractionParams{});
  EXPECT_TRUE(diagnostics.empty()) << diagnostics.format();
}

TEST(ConfigSections, ReadsEveryKeyInInternalUnits) {
  const YAML::Node root = YAML::Load(
      "medium:\n"
      "  temperature: 300\n"  // bare: K
      "  concentration: 10 mM\n"
      "  valence: 2\n"
      "  relative_permittivity: 78.5\n"
      "  surface_potential: 0.15\n"  // bare: V
      "  hamaker: 2.2e-20\n"         // bare: J
      "  debye_convention: paper_eq3\n"
      "interaction:\n"
      "  integration: bands\n"
      "  bands: 16\n"
      "  cutoff: 1.2e-8\n"  // bare: m
      "  mechanical_gap: 1 nm\n"
      "  vdw_switch_angle: 70 deg\n"
      "  skip_dl_above: 80 deg\n"
      "  skip_vdw_between: [20 deg, 1 rad]\n"
      "  parallel_tolerance: 0.25 deg\n"
      "  contact:\n"
      "    modulus: 2e7\n"  // bare: Pa
      "    normal_stiffness: 60 N/m\n"
      "    stiffness_ratio: 2.5\n"
      "    friction: 0.4\n"
      "    rolling_friction: 0.1\n"
      "    radius: equal_area_disc\n"
      "    point: closest_points\n");
  Diagnostics diagnostics("in.yaml");
  const physics::MediumParams medium = readMedium(findKey(root, "medium"), "medium", diagnostics);
  const physics::InteractionParams interaction =
      readInteraction(findKey(root, "interaction"), "interaction", diagnostics);
  ASSERT_TRUE(diagnostics.empty()) << diagnostics.format();
  EXPECT_EQ(medium.temperature, 300.0);
  EXPECT_DOUBLE_EQ(medium.ionDensity, 0.01 * 1000 * 6.02214076e23 * 1e-27);
  EXPECT_EQ(medium.valence, 2.0);
  EXPECT_EQ(medium.relativePermittivity, 78.5);
  EXPECT_EQ(medium.surfacePotential, 0.15);
  EXPECT_DOUBLE_EQ(medium.hamaker, 22.0);
  EXPECT_EQ(medium.debyeConvention, physics::DebyeConvention::PaperEq3);
  EXPECT_EQ(interaction.integration, physics::Integration::Bands);
  EXPECT_EQ(interaction.bands, 16);
  EXPECT_DOUBLE_EQ(interaction.cutoff, 12.0);
  EXPECT_EQ(interaction.mechanicalGap, 1.0);
  EXPECT_DOUBLE_EQ(interaction.vdwSwitchAngle, 70 * kDegree);
  EXPECT_DOUBLE_EQ(interaction.skipDoubleLayerAbove, 80 * kDegree);
  EXPECT_DOUBLE_EQ(interaction.skipVdwFrom, 20 * kDegree);
  EXPECT_EQ(interaction.skipVdwTo, 1.0);
  EXPECT_DOUBLE_EQ(interaction.parallelTolerance, 0.25 * kDegree);
  EXPECT_DOUBLE_EQ(interaction.contactModulus, 20.0);
  EXPECT_DOUBLE_EQ(interaction.normalStiffness, 6e4);
  EXPECT_EQ(interaction.stiffnessRatio, 2.5);
  EXPECT_EQ(interaction.friction, 0.4);
  EXPECT_EQ(interaction.rollingFriction, 0.1);
  EXPECT_EQ(interaction.contactRadius, physics::ContactRadius::EqualAreaDisc);
  EXPECT_EQ(interaction.contactPoint, physics::ContactPoint::ClosestPoints);
}

TEST(ConfigSections, DescriptionOfTheDefaults) {
  EXPECT_EQ(YAML::Dump(describeMedium(physics::MediumParams::paperTable1(0.16))),
            "temperature: 293 K\n"
            "concentration: 0.16 mol/L\n"
            "valence: 1\n"
            "relative_permittivity: 80.1\n"
            "surface_potential: 200 mV\n"
            "hamaker: 1e-19 J\n"
            "debye_convention: si");
  EXPECT_EQ(YAML::Dump(describeInteraction(physics::InteractionParams{})),
            "integration: exact\n"
            "bands: 8\n"
            "cutoff: 10 nm\n"
            "mechanical_gap: 0.9 nm\n"
            "vdw_switch_angle: 73 deg\n"
            "skip_dl_above: never\n"
            "skip_vdw_between: never\n"
            "parallel_tolerance: 0.5 deg\n"
            "dlvo_scale: 1\n"
            "colloid_forces: printed\n"
            "contact:\n"
            "  modulus: 10 MPa\n"
            "  stiffness_ratio: 2\n"
            "  friction: 0.5\n"
            "  rolling_friction: 0.15\n"
            "  radius: equal_volume_sphere\n"
            "  point: region");
}

TEST(ConfigSections, DescriptionReadsBackToTheSameDefaults) {
  expectSameMedium(mediumRoundTrip(physics::MediumParams::paperTable1(0.16)),
                   physics::MediumParams::paperTable1(0.16));
  expectSameInteraction(interactionRoundTrip(physics::InteractionParams{}),
                        physics::InteractionParams{});
}

TEST(ConfigSections, DescriptionReadsBackBitwiseForAwkwardValues) {
  physics::MediumParams medium;
  medium.temperature = 287.31;
  medium.ionDensity = units::ionDensityFromMolPerLitre(0.0123);
  medium.valence = 2;
  medium.relativePermittivity = 78.54;
  medium.surfacePotential = 0.1234567;
  medium.hamaker = 22.1;
  medium.debyeConvention = physics::DebyeConvention::PaperEq3;
  const physics::MediumParams mediumBack = mediumRoundTrip(medium);
  expectSameMedium(mediumBack, medium);

  physics::InteractionParams interaction;
  interaction.integration = physics::Integration::Bands;
  interaction.bands = 37;
  interaction.cutoff = 1.0 / 3.0;
  interaction.mechanicalGap = 0.35;
  interaction.vdwSwitchAngle = 61.5 * kDegree;
  interaction.skipDoubleLayerAbove = 1.0 / 3.0;  // radians with no short form in degrees
  interaction.skipVdwFrom = 12 * kDegree;
  interaction.skipVdwTo = 77 * kDegree;
  interaction.parallelTolerance = 0.0;
  interaction.dlvoScale = 1.0 / 7.0;  // no short decimal form
  interaction.contactModulus = 12.5;
  interaction.normalStiffness = 6e4;
  interaction.stiffnessRatio = 1.75;
  interaction.friction = 0.0;
  interaction.rollingFriction = 0.3;
  interaction.contactRadius = physics::ContactRadius::HalfThickness;
  interaction.contactPoint = physics::ContactPoint::ClosestPoints;
  expectSameInteraction(interactionRoundTrip(interaction), interaction);

  const YAML::Node text = describeInteraction(interaction);
  EXPECT_EQ(text["vdw_switch_angle"].Scalar(), "61.5 deg");
  EXPECT_EQ(text["skip_vdw_between"][1].Scalar(), "77 deg");
  EXPECT_EQ(text["contact"]["normal_stiffness"].Scalar(), "60 N/m");
  EXPECT_EQ(text["contact"]["radius"].Scalar(), "half_thickness");
  EXPECT_EQ(text["contact"]["point"].Scalar(), "closest_points");
  EXPECT_EQ(describeMedium(medium)["concentration"].Scalar(), "0.0123 mol/L");
  EXPECT_EQ(describeMedium(medium)["hamaker"].Scalar(), "22.1 zJ");  // not 2.2100000000000002e-20 J
  EXPECT_EQ(describeMedium(medium)["surface_potential"].Scalar(), "123.4567 mV");
  EXPECT_EQ(text["cutoff"].Scalar(), "0.3333333333333333 nm");
}

TEST(ConfigSections, EveryRangeErrorIsReported) {
  const YAML::Node root = YAML::Load(
      "medium:\n"                       // 1
      "  valence: 0\n"                  // 2
      "  relative_permittivity: -1\n"   // 3
      "  surface_potential: -1 mV\n"    // 4
      "  hamaker: 0 J\n"                // 5
      "  debye_convention: SI\n"        // 6
      "  concentration: 0\n"            // 7
      "interaction:\n"                  // 8
      "  integration: band\n"           // 9
      "  bands: 5000\n"                 // 10
      "  cutoff: 0 nm\n"                // 11
      "  mechanical_gap: -0.1 nm\n"     // 12
      "  vdw_switch_angle: 91 deg\n"    // 13
      "  skip_dl_above: -1 deg\n"       // 14
      "  skip_vdw_between: [10 deg]\n"  // 15
      "  parallel_tolerance: 2 rad\n"   // 16
      "  contact:\n"                    // 17
      "    normal_stiffness: 0 N/m\n"   // 18
      "    stiffness_ratio: 0\n"        // 19
      "    friction: -0.1\n"            // 20
      "    rolling_friction: -1\n"      // 21
      "    radius: sphere\n"            // 22
      "    modulus: 10\n"               // 23: 10 Pa, valid
      "    moduls: 10 MPa\n"            // 24
      "    point: centroid\n");         // 25
  Diagnostics diagnostics("s.yaml");
  const physics::MediumParams medium = readMedium(findKey(root, "medium"), "medium", diagnostics);
  const physics::InteractionParams interaction =
      readInteraction(findKey(root, "interaction"), "interaction", diagnostics);
  EXPECT_EQ(diagnostics.format(),
            "s.yaml:7:18: medium.concentration: must be > 0, got \"0\" (expected a "
            "concentration, e.g. \"0.16 mol/L\")\n"
            "s.yaml:2:12: medium.valence: must be > 0, got \"0\" (expected a number, e.g. "
            "\"0.5\")\n"
            "s.yaml:3:26: medium.relative_permittivity: must be > 0, got \"-1\" (expected a "
            "number, e.g. \"0.5\")\n"
            "s.yaml:4:22: medium.surface_potential: must be >= 0, got \"-1 mV\" (expected a "
            "potential, e.g. \"200 mV\")\n"
            "s.yaml:5:12: medium.hamaker: must be > 0, got \"0 J\" (expected an energy, e.g. "
            "\"1e-19 J\")\n"
            "s.yaml:6:21: medium.debye_convention: unknown value \"SI\" (did you mean \"si\"?) "
            "(expected one of si, paper_eq3)\n"
            "s.yaml:9:16: interaction.integration: unknown value \"band\" (did you mean "
            "\"bands\"?) (expected one of exact, bands)\n"
            "s.yaml:10:10: interaction.bands: must be between 1 and 4096, got \"5000\" "
            "(expected an integer, e.g. \"8\")\n"
            "s.yaml:11:11: interaction.cutoff: must be > 0, got \"0 nm\" (expected a length, "
            "e.g. \"40 nm\")\n"
            "s.yaml:12:19: interaction.mechanical_gap: must be >= 0, got \"-0.1 nm\" (expected "
            "a length, e.g. \"40 nm\")\n"
            "s.yaml:13:21: interaction.vdw_switch_angle: must be between 0 and 90 deg, got "
            "\"91 deg\" (expected an angle, e.g. \"10 deg\")\n"
            "s.yaml:14:18: interaction.skip_dl_above: must be between 0 and 90 deg, got "
            "\"-1 deg\" (expected an angle, e.g. \"10 deg\")\n"
            "s.yaml:15:21: interaction.skip_vdw_between: must be a list of two angles, got a "
            "list (expected a list of two angles, e.g. [10 deg, 80 deg], or never)\n"
            "s.yaml:16:23: interaction.parallel_tolerance: must be between 0 and 90 deg, got "
            "\"2 rad\" (expected an angle, e.g. \"10 deg\")\n"
            "s.yaml:24:5: interaction.contact.moduls: unknown key 'moduls' (did you mean "
            "'modulus'?)\n"
            "s.yaml:18:23: interaction.contact.normal_stiffness: must be > 0, got \"0 N/m\" "
            "(expected a stiffness, e.g. \"60 N/m\")\n"
            "s.yaml:19:22: interaction.contact.stiffness_ratio: must be > 0, got \"0\" "
            "(expected a number, e.g. \"0.5\")\n"
            "s.yaml:20:15: interaction.contact.friction: must be >= 0, got \"-0.1\" (expected "
            "a number, e.g. \"0.5\")\n"
            "s.yaml:21:23: interaction.contact.rolling_friction: must be >= 0, got \"-1\" "
            "(expected a number, e.g. \"0.5\")\n"
            "s.yaml:22:13: interaction.contact.radius: unknown value \"sphere\" (expected one "
            "of equal_volume_sphere, half_thickness, equal_area_disc)\n"
            "s.yaml:25:12: interaction.contact.point: unknown value \"centroid\" (expected one "
            "of region, closest_points)\n");
  // Rejected values leave the defaults in place; the valid one is taken.
  EXPECT_EQ(medium.valence, 1.0);
  EXPECT_EQ(interaction.bands, 8);
  EXPECT_DOUBLE_EQ(interaction.contactModulus, 1e-5);
}

TEST(ConfigSections, SkipsAcceptNeverAndOrderedBounds) {
  Diagnostics diagnostics("s.yaml");
  const YAML::Node root = YAML::Load(
      "a: {skip_dl_above: never, skip_vdw_between: never}\n"
      "b: {skip_vdw_between: [30 deg, 30 deg], vdw_switch_angle: 90 deg}\n"
      "c: {skip_vdw_between: [40 deg, 95 deg]}\n");
  const physics::InteractionParams a = readInteraction(findKey(root, "a"), "a", diagnostics);
  EXPECT_LT(a.skipDoubleLayerAbove, 0);
  EXPECT_LT(a.skipVdwFrom, 0);
  const physics::InteractionParams b = readInteraction(findKey(root, "b"), "b", diagnostics);
  EXPECT_DOUBLE_EQ(b.skipVdwFrom, 30 * kDegree);
  EXPECT_DOUBLE_EQ(b.skipVdwTo, 30 * kDegree);
  EXPECT_DOUBLE_EQ(b.vdwSwitchAngle, 90 * kDegree);
  EXPECT_TRUE(diagnostics.empty()) << diagnostics.format();
  readInteraction(findKey(root, "c"), "c", diagnostics);
  EXPECT_EQ(diagnostics.format(),
            "s.yaml:3:32: c.skip_vdw_between[1]: must be between 0 and 90 deg, got \"95 deg\" "
            "(expected an angle, e.g. \"10 deg\")\n");
}

TEST(ConfigSections, SurfacePotentialBeyondTheTableIsRefused) {
  Diagnostics diagnostics("s.yaml");
  const YAML::Node root = YAML::Load("medium:\n  surface_potential: 1.2 V\n");
  readMedium(findKey(root, "medium"), "medium", diagnostics);
  EXPECT_EQ(diagnostics.format(),
            "s.yaml:2:22: medium.surface_potential: too large: phi0 = v e psi0 / (k T) = 47.53 "
            "exceeds 40 at this temperature and valence\n");
}

TEST(ConfigSections, SectionThatIsNotAMap) {
  Diagnostics diagnostics("s.yaml");
  const YAML::Node root = YAML::Load("medium: 3\n");
  expectSameMedium(readMedium(findKey(root, "medium"), "medium", diagnostics),
                   physics::MediumParams::paperTable1(0.16));
  EXPECT_EQ(diagnostics.format(),
            "s.yaml:1:9: medium: must be a map of keys, got \"3\" (expected keys temperature, "
            "concentration, valence, relative_permittivity, surface_potential, hamaker, "
            "debye_convention)\n");
}

TEST(PairConfig, CompleteFileInInternalUnits) {
  Diagnostics diagnostics(kFixtures + "valid.yaml");
  const std::optional<PairSweepConfig> config =
      loadPairConfig(kFixtures + "valid.yaml", diagnostics);
  ASSERT_TRUE(config.has_value()) << diagnostics.format();
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_EQ(config->sourceFile, kFixtures + "valid.yaml");

  ASSERT_TRUE(config->platelet1.has_value());
  const geometry::Prism& p1 = *config->platelet1;
  EXPECT_DOUBLE_EQ(p1.thickness(), 40.0);
  EXPECT_EQ(p1.edgeCount(), 4);
  EXPECT_NEAR(p1.polygon().area(), 900.0 * 600.0, 1e-6);
  EXPECT_NEAR(p1.polygon().centroid().norm(), 0.0, 1e-9);  // re-centred
  for (const Vec2& v : p1.polygon().vertices()) {
    EXPECT_NEAR(std::abs(v.x()), 450.0, 1e-9);
    EXPECT_NEAR(std::abs(v.y()), 300.0, 1e-9);
  }

  ASSERT_TRUE(config->platelet2.has_value());
  const geometry::Prism& p2 = *config->platelet2;
  EXPECT_DOUBLE_EQ(p2.thickness(), 60.0);
  EXPECT_EQ(p2.edgeCount(), 3);
  EXPECT_NEAR(p2.polygon().area(), 0.5 * 900.0 * 800.0, 1e-6);  // metres -> nm
  EXPECT_NEAR(p2.polygon().centroid().norm(), 0.0, 1e-9);

  EXPECT_DOUBLE_EQ(config->spin1, 17 * kDegree);
  EXPECT_DOUBLE_EQ(config->offset.x(), 100.0);
  EXPECT_DOUBLE_EQ(config->offset.y(), -50.0);
  ASSERT_EQ(config->thetas.size(), 4u);
  EXPECT_EQ(config->thetas[0], 0.0);
  EXPECT_EQ(config->thetas[1], 30 * kDegree);
  EXPECT_EQ(config->thetas[2], 60 * kDegree);
  EXPECT_EQ(config->thetas[3], 90 * kDegree);
  EXPECT_EQ(config->gaps, (std::vector<double>{0.5, 1.0, 2.5}));

  EXPECT_EQ(config->medium.temperature, 300.0);
  EXPECT_DOUBLE_EQ(config->medium.ionDensity, units::ionDensityFromMolPerLitre(0.01));
  EXPECT_EQ(config->medium.valence, 2.0);
  EXPECT_EQ(config->medium.relativePermittivity, 78.5);
  EXPECT_DOUBLE_EQ(config->medium.surfacePotential, 0.15);
  EXPECT_DOUBLE_EQ(config->medium.hamaker, 22.0);
  EXPECT_EQ(config->medium.debyeConvention, physics::DebyeConvention::PaperEq3);

  const physics::InteractionParams& in = config->interaction;
  EXPECT_EQ(in.integration, physics::Integration::Bands);
  EXPECT_EQ(in.bands, 16);
  EXPECT_EQ(in.cutoff, 12.0);
  EXPECT_EQ(in.mechanicalGap, 1.0);
  EXPECT_DOUBLE_EQ(in.vdwSwitchAngle, 70 * kDegree);
  EXPECT_DOUBLE_EQ(in.skipDoubleLayerAbove, 80 * kDegree);
  EXPECT_DOUBLE_EQ(in.skipVdwFrom, 20 * kDegree);
  EXPECT_DOUBLE_EQ(in.skipVdwTo, 60 * kDegree);
  EXPECT_DOUBLE_EQ(in.parallelTolerance, 0.25 * kDegree);
  EXPECT_EQ(in.contactModulus, 20.0);
  EXPECT_DOUBLE_EQ(in.normalStiffness, 6e4);
  EXPECT_EQ(in.stiffnessRatio, 2.5);
  EXPECT_EQ(in.friction, 0.4);
  EXPECT_EQ(in.rollingFriction, 0.1);
  EXPECT_EQ(in.contactRadius, physics::ContactRadius::HalfThickness);
}

TEST(PairConfig, MinimalFileTakesTheDefaults) {
  Diagnostics diagnostics(kFixtures + "minimal.yaml");
  const std::optional<PairSweepConfig> config =
      loadPairConfig(kFixtures + "minimal.yaml", diagnostics);
  ASSERT_TRUE(config.has_value()) << diagnostics.format();
  EXPECT_EQ(config->spin1, 0.0);
  EXPECT_EQ(config->offset, Vec2::Zero());
  EXPECT_EQ(config->thetas, (std::vector<double>{0.0}));
  EXPECT_EQ(config->gaps, (std::vector<double>{2.0}));  // count 1 means [from]
  expectSameMedium(config->medium, physics::MediumParams::paperTable1(0.16));
  expectSameInteraction(config->interaction, physics::InteractionParams{});
}

TEST(PairConfig, EveryErrorOfABadFileIsCollected) {
  const std::string path = kFixtures + "errors.yaml";
  Diagnostics diagnostics(path);
  EXPECT_FALSE(loadPairConfig(path, diagnostics).has_value());
  const Result<geometry::ConvexPolygon> reflex =
      geometry::ConvexPolygon::create({Vec2(0, 0), Vec2(1000, 0), Vec2(200, 200), Vec2(0, 1000)});
  ASSERT_FALSE(reflex.ok());
  EXPECT_EQ(diagnostics.format(),
            path +
                ":23:1: outputs: unknown key 'outputs' (expected one of pair, medium, "
                "interaction)\n" +
                path +
                ":14:3: pair.extra: unknown key 'extra' (expected one of platelet_1, "
                "platelet_2, spin_1, offset, theta_deg, gap_nm)\n" +
                path +
                ":6:5: pair.platelet_1.thikness: unknown key 'thikness' (did you mean "
                "'thickness'?)\n" +
                path + ":4:14: pair.platelet_1.polygon: " + reflex.error() +
                " (expected a strictly convex polygon, vertices in order)\n" + path +
                ":4:5: pair.platelet_1.thickness: missing required key 'thickness' "
                "(expected a length, e.g. \"40 nm\")\n" +
                path +
                ":9:19: pair.platelet_2.polygon_unit: unknown length unit \"mj\" "
                "(expected one of m, cm, mm, um, nm, A, pm)\n" +
                path +
                ":10:16: pair.platelet_2.thickness: must be > 0, got \"-40 nm\" "
                "(expected a length, e.g. \"40 nm\")\n" +
                path + ":11:11: pair.spin_1: an angle needs a unit, e.g. \"10 deg\"\n" + path +
                ":12:18: pair.theta_deg[1]: must be between 0 and 90 deg, got \"95\" "
                "(expected a list of numbers in deg, e.g. [1, 2, 5], or {from: 1, to: "
                "10, count: 10})\n" +
                path +
                ":13:36: pair.gap_nm.count: must be between 1 and 1000000, got \"0\" (expected an "
                "integer, e.g. \"10\")\n" +
                path +
                ":16:16: medium.temperature: must be > 0, got \"-3 K\" (expected a "
                "temperature, e.g. \"293 K\")\n" +
                path +
                ":17:18: medium.concentration: \"3 K\" is a temperature, expected a "
                "concentration, e.g. \"0.16 mol/L\"\n" +
                path +
                ":19:10: interaction.bands: must be between 1 and 4096, got \"0\" "
                "(expected an integer, e.g. \"8\")\n" +
                path +
                ":20:21: interaction.skip_vdw_between: the first angle must not exceed "
                "the second, got [\"60 deg\", \"20 deg\"] (expected a list of two "
                "angles, e.g. [10 deg, 80 deg], or never)\n" +
                path +
                ":22:14: interaction.contact.modulus: must be > 0, got \"-3 MPa\" "
                "(expected a pressure, e.g. \"10 MPa\")\n");
}

class PairYamlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("claydem_pair_config_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // Loads `text` as a pair file; `errors` receives the formatted diagnostics with the
  // folder stripped ("in.yaml:3:5: ...").
  std::optional<PairSweepConfig> load(const std::string& text, std::string& errors) {
    const std::string path = (folder_ / "in.yaml").string();
    std::ofstream(path) << text;
    Diagnostics diagnostics("in.yaml");
    std::optional<PairSweepConfig> config = loadPairConfig(path, diagnostics);
    errors = diagnostics.format();
    EXPECT_EQ(config.has_value(), diagnostics.empty());
    return config;
  }

  static std::string withSweep(const std::string& sweep) {
    return "pair:\n"
           "  platelet_1: {polygon: [[0, 0], [1, 0], [0, 1]], polygon_unit: nm, thickness: 1 nm}\n"
           "  platelet_2: {polygon: [[0, 0], [1, 0], [0, 1]], polygon_unit: nm, thickness: 1 "
           "nm}\n" +
           sweep;
  }

  std::filesystem::path folder_;
};

TEST_F(PairYamlTest, RangesIncludeBothEnds) {
  std::string errors;
  const auto config = load(withSweep("  theta_deg: {from: 0, to: 90, count: 91}\n"
                                     "  gap_nm: {from: 0.5, to: 10, count: 20}\n"),
                           errors);
  ASSERT_TRUE(config.has_value()) << errors;
  ASSERT_EQ(config->thetas.size(), 91u);
  for (int i = 0; i <= 90; ++i) EXPECT_EQ(config->thetas[i], i * kDegree) << i;
  ASSERT_EQ(config->gaps.size(), 20u);
  EXPECT_EQ(config->gaps.front(), 0.5);
  EXPECT_EQ(config->gaps.back(), 10.0);
  EXPECT_DOUBLE_EQ(config->gaps[1], 1.0);
  EXPECT_DOUBLE_EQ(config->gaps[10], 5.5);
}

TEST_F(PairYamlTest, DescendingRangeAndUnitsInsideASweep) {
  std::string errors;
  const auto config = load(withSweep("  theta_deg: {from: 90, to: 0, count: 3}\n"
                                     "  gap_nm: [\"0.002 um\", 1e1, 3]\n"),
                           errors);
  ASSERT_TRUE(config.has_value()) << errors;
  EXPECT_EQ(config->thetas, (std::vector<double>{90 * kDegree, 45 * kDegree, 0.0}));
  ASSERT_EQ(config->gaps.size(), 3u);
  EXPECT_DOUBLE_EQ(config->gaps[0], 2.0);
  EXPECT_EQ(config->gaps[1], 10.0);
  EXPECT_EQ(config->gaps[2], 3.0);
}

TEST_F(PairYamlTest, MissingRequiredKeysAreReportedAtTheParentMap) {
  std::string errors;
  EXPECT_FALSE(load("medium: {}\n", errors).has_value());
  EXPECT_EQ(errors,
            "in.yaml:1:1: pair: missing required key 'pair' (expected a map with platelet_1, "
            "platelet_2, theta_deg, gap_nm)\n");
  EXPECT_FALSE(load("pair:\n"
                    "  spin_1: 3 deg\n"
                    "  offset: [1, 2, 3]\n",
                    errors)
                   .has_value());
  EXPECT_EQ(errors,
            "in.yaml:2:3: pair.platelet_1: missing required key 'platelet_1' (expected a map "
            "with keys polygon, polygon_unit, thickness)\n"
            "in.yaml:2:3: pair.platelet_2: missing required key 'platelet_2' (expected a map "
            "with keys polygon, polygon_unit, thickness)\n"
            "in.yaml:3:11: pair.offset: must be a list of two numbers, got a list (expected "
            "[x, y] in um, e.g. [0.1, 0])\n"
            "in.yaml:2:3: pair.theta_deg: missing required key 'theta_deg' (expected a list of "
            "numbers in deg, e.g. [1, 2, 5], or {from: 1, to: 10, count: 10})\n"
            "in.yaml:2:3: pair.gap_nm: missing required key 'gap_nm' (expected a list of "
            "numbers in nm, e.g. [1, 2, 5], or {from: 1, to: 10, count: 10})\n");
}

TEST_F(PairYamlTest, RangeKeysAndEmptyLists) {
  std::string errors;
  EXPECT_FALSE(load(withSweep("  theta_deg: []\n"
                              "  gap_nm: {from: 1, count: 2.5, step: 1}\n"),
                    errors)
                   .has_value());
  EXPECT_EQ(errors,
            "in.yaml:4:14: pair.theta_deg: must not be empty, got a list (expected a list of "
            "numbers in deg, e.g. [1, 2, 5], or {from: 1, to: 10, count: 10})\n"
            "in.yaml:5:33: pair.gap_nm.step: unknown key 'step' (expected one of from, to, "
            "count)\n"
            "in.yaml:5:11: pair.gap_nm.to: missing required key 'to' (expected a list of "
            "numbers in nm, e.g. [1, 2, 5], or {from: 1, to: 10, count: 10})\n"
            "in.yaml:5:28: pair.gap_nm.count: must be an integer, got \"2.5\" (expected an "
            "integer, e.g. \"8\")\n");
}

TEST_F(PairYamlTest, ThetaRangeEndsMustBeAcute) {
  std::string errors;
  EXPECT_FALSE(load(withSweep("  theta_deg: {from: -5, to: 90, count: 3}\n  gap_nm: [1]\n"), errors)
                   .has_value());
  EXPECT_EQ(errors,
            "in.yaml:4:21: pair.theta_deg.from: must be between 0 and 90 deg, got \"-5\" "
            "(expected a list of numbers in deg, e.g. [1, 2, 5], or {from: 1, to: 10, count: "
            "10})\n");
}

TEST_F(PairYamlTest, PolygonProblemsPointAtThePolygon) {
  std::string errors;
  EXPECT_FALSE(load("pair:\n"
                    "  platelet_1:\n"
                    "    polygon: [[0, 0], [1, 0], [1, \"2 K\"], [0]]\n"
                    "    thickness: 1 nm\n"
                    "  platelet_2:\n"
                    "    polygon: [[0, 0], [1, 0]]\n"
                    "    thickness: 1 nm\n"
                    "  theta_deg: [0]\n"
                    "  gap_nm: [1]\n",
                    errors)
                   .has_value());
  const Result<geometry::ConvexPolygon> two =
      geometry::ConvexPolygon::create({Vec2(0, 0), Vec2(1e9, 0)});
  ASSERT_FALSE(two.ok());
  EXPECT_EQ(errors,
            "in.yaml:3:35: pair.platelet_1.polygon[2][1]: \"2 K\" is a temperature, expected a "
            "length, e.g. \"40 nm\"\n"
            "in.yaml:3:43: pair.platelet_1.polygon[3]: must be a vertex [x, y], got a list "
            "(expected a list of [x, y] vertices, e.g. [[0, 0], [1, 0], [0, 1]])\n"
            "in.yaml:6:14: pair.platelet_2.polygon: " +
                two.error() + " (expected a strictly convex polygon, vertices in order)\n");
}

TEST_F(PairYamlTest, SyntaxErrorStopsWithItsLine) {
  std::string errors;
  EXPECT_FALSE(load("pair:\n  theta_deg: [0, 1\n", errors).has_value());
  EXPECT_EQ(errors, "in.yaml:3:1: YAML syntax error: end of sequence flow not found\n");
}

TEST_F(PairYamlTest, FileThatIsNotAMap) {
  std::string errors;
  EXPECT_FALSE(load("- 1\n- 2\n", errors).has_value());
  EXPECT_EQ(errors,
            "in.yaml:1:1: the file must be a map with keys pair, medium, interaction, got a list "
            "(expected a pair sweep file (SPEC 12))\n");
}

}  // namespace
}  // namespace claydem::engine
