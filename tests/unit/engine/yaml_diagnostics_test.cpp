// engine/config/yaml_diagnostics: messages "FILE:LINE:COL: key.path: message (expected ...)"
// with 1-based positions, unknown keys with the nearest known key, missing keys at the
// parent map, typed readers, and syntax errors with their line.
#include "engine/config/yaml_diagnostics.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "physics/units.hpp"

namespace claydem::engine {
namespace {

using physics::Dimension;

const char* kDocument =
    "medium:\n"                // line 1
    "  temperature: 293 K\n"   // line 2
    "  thikness: 3\n"          // line 3
    "  hamaker: 1e-19\n"       // line 4
    "  modulus: \"-3 MPa\"\n"  // line 5
    "  angle: 10\n"            // line 6
    "  bands: 8.5\n"           // line 7
    "  integration: exat\n"    // line 8
    "  list: [1, 2]\n"         // line 9
    "  count: 12\n";           // line 10

TEST(EditDistance, Levenshtein) {
  EXPECT_EQ(editDistance("", ""), 0);
  EXPECT_EQ(editDistance("abc", ""), 3);
  EXPECT_EQ(editDistance("thikness", "thickness"), 1);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(editDistance("flaw", "lawn"), 2);
}

TEST(NearestKey, SuggestsOnlyCloseKeys) {
  EXPECT_EQ(nearestKey("thikness", {"polygon", "polygon_unit", "thickness"}), "thickness");
  EXPECT_EQ(nearestKey("polygon_units", {"polygon", "polygon_unit", "thickness"}), "polygon_unit");
  EXPECT_EQ(nearestKey("zzzzzz", {"polygon", "polygon_unit", "thickness"}), "");
  // distance 2 is always allowed, even for short keys
  EXPECT_EQ(nearestKey("ab", {"xy", "abcd"}), "xy");
  EXPECT_EQ(nearestKey("ab", {"abcde"}), "");
}

TEST(Diagnostics, FormatWithAndWithoutPosition) {
  Diagnostics diagnostics("scenarios/paper/n0.16.yaml");
  EXPECT_TRUE(diagnostics.empty());
  diagnostics.addAtLine(14, 7, "contact.modulus", "must be > 0, got \"-3 MPa\"",
                        "a pressure, e.g. \"10 MPa\"");
  diagnostics.addAtLine(0, 0, "", "cannot open the file");
  diagnostics.addAtLine(3, 1, "pair", "missing required key 'pair'");
  EXPECT_FALSE(diagnostics.empty());
  EXPECT_EQ(diagnostics.format(),
            "scenarios/paper/n0.16.yaml:14:7: contact.modulus: must be > 0, got \"-3 MPa\" "
            "(expected a pressure, e.g. \"10 MPa\")\n"
            "scenarios/paper/n0.16.yaml: cannot open the file\n"
            "scenarios/paper/n0.16.yaml:3:1: pair: missing required key 'pair'\n");
}

TEST(Diagnostics, UnknownKeysNameTheNearestKnownKeyAtTheKeyPosition) {
  const YAML::Node root = YAML::Load(kDocument);
  Diagnostics diagnostics("in.yaml");
  EXPECT_FALSE(diagnostics.checkKeys(
      findKey(root, "medium"), "medium",
      {"temperature", "thickness", "hamaker", "modulus", "angle", "bands", "integration", "list"}));
  ASSERT_EQ(diagnostics.items().size(), 2u);
  EXPECT_EQ(diagnostics.items()[0].line, 3);
  EXPECT_EQ(diagnostics.items()[0].column, 3);
  EXPECT_EQ(diagnostics.items()[0].keyPath, "medium.thikness");
  EXPECT_EQ(diagnostics.format(),
            "in.yaml:3:3: medium.thikness: unknown key 'thikness' (did you mean 'thickness'?)\n"
            "in.yaml:10:3: medium.count: unknown key 'count' (expected one of temperature, "
            "thickness, hamaker, modulus, angle, bands, integration, list)\n");
}

TEST(Diagnostics, CheckKeysAcceptsAbsentSectionsAndRejectsNonMaps) {
  Diagnostics diagnostics("in.yaml");
  const YAML::Node root = YAML::Load("a: 3\nb:\n");
  EXPECT_TRUE(diagnostics.checkKeys(findKey(root, "missing"), "missing", {"x"}));
  EXPECT_TRUE(diagnostics.checkKeys(findKey(root, "b"), "b", {"x"}));  // empty section
  EXPECT_TRUE(diagnostics.empty());
  EXPECT_FALSE(diagnostics.checkKeys(findKey(root, "a"), "a", {"x", "y"}));
  EXPECT_EQ(diagnostics.format(),
            "in.yaml:1:4: a: must be a map of keys, got \"3\" (expected keys x, y)\n");
}

TEST(Diagnostics, DuplicateKeysAreReported) {
  Diagnostics diagnostics("in.yaml");
  const YAML::Node root = YAML::Load("x: 1\ny: 2\nx: 3\n");
  EXPECT_FALSE(diagnostics.checkKeys(root, "", {"x", "y"}));
  EXPECT_EQ(diagnostics.format(), "in.yaml:3:1: x: duplicate key 'x'\n");
}

TEST(Diagnostics, QuantitiesFromStringsAndNumbers) {
  const YAML::Node root = YAML::Load(kDocument);
  const YAML::Node medium = findKey(root, "medium");
  Diagnostics diagnostics("in.yaml");
  EXPECT_EQ(diagnostics.quantity(medium, "temperature", "medium", Dimension::Temperature, 1.0),
            293.0);
  // a YAML number means SI
  EXPECT_DOUBLE_EQ(*diagnostics.quantity(medium, "hamaker", "medium", Dimension::Energy, 1.0),
                   100.0);
  // absent: the fallback, silently
  EXPECT_EQ(diagnostics.quantity(medium, "cutoff", "medium", Dimension::Length, 10.0), 10.0);
  // key unit: bare numbers in degrees
  EXPECT_DOUBLE_EQ(*diagnostics.quantity(medium, "angle", "medium", Dimension::Angle, std::nullopt,
                                         units::kDegree),
                   10 * units::kDegree);
  EXPECT_TRUE(diagnostics.empty()) << diagnostics.format();
}

TEST(Diagnostics, QuantityErrorsCarryPositionAndMessage) {
  const YAML::Node root = YAML::Load(kDocument);
  const YAML::Node medium = findKey(root, "medium");
  Diagnostics diagnostics("in.yaml");
  EXPECT_EQ(diagnostics.quantity(medium, "temperature", "medium", Dimension::Pressure, 1.0),
            std::nullopt);
  EXPECT_EQ(diagnostics.quantity(medium, "angle", "medium", Dimension::Angle, 0.0), std::nullopt);
  EXPECT_EQ(diagnostics.quantity(medium, "list", "medium", Dimension::Length, 0.0), std::nullopt);
  EXPECT_EQ(diagnostics.quantity(medium, "thickness", "medium", Dimension::Length, std::nullopt),
            std::nullopt);
  EXPECT_EQ(diagnostics.format(),
            "in.yaml:2:16: medium.temperature: \"293 K\" is a temperature, expected a pressure, "
            "e.g. \"10 MPa\"\n"
            "in.yaml:6:10: medium.angle: an angle needs a unit, e.g. \"10 deg\"\n"
            "in.yaml:9:9: medium.list: must be a single value, got a list (expected a length, "
            "e.g. \"40 nm\")\n"
            "in.yaml:2:3: medium.thickness: missing required key 'thickness' (expected a "
            "length, e.g. \"40 nm\")\n");
}

TEST(Diagnostics, RejectValueQuotesTheText) {
  const YAML::Node root = YAML::Load(kDocument);
  const YAML::Node medium = findKey(root, "medium");
  Diagnostics diagnostics("in.yaml");
  const std::optional<double> modulus =
      diagnostics.quantity(medium, "modulus", "medium", Dimension::Pressure, 10.0);
  ASSERT_TRUE(modulus.has_value());
  EXPECT_DOUBLE_EQ(*modulus, -3.0);
  diagnostics.rejectValue(medium, "modulus", "medium", "must be > 0",
                          physics::describeExpected(Dimension::Pressure));
  EXPECT_EQ(diagnostics.format(),
            "in.yaml:5:12: medium.modulus: must be > 0, got \"-3 MPa\" (expected a pressure, "
            "e.g. \"10 MPa\")\n");
}

TEST(Diagnostics, IntegersAndChoices) {
  const YAML::Node root = YAML::Load(kDocument);
  const YAML::Node medium = findKey(root, "medium");
  Diagnostics diagnostics("in.yaml");
  EXPECT_EQ(diagnostics.integer(medium, "count", "medium", std::nullopt), 12);
  EXPECT_EQ(diagnostics.integer(medium, "absent", "medium", 8), 8);
  EXPECT_EQ(diagnostics.integer(medium, "bands", "medium", 8), std::nullopt);
  EXPECT_EQ(diagnostics.choice(medium, "integration", "medium", {"exact", "bands"}, "exact"),
            std::nullopt);
  EXPECT_EQ(diagnostics.choice(medium, "absent", "medium", {"exact", "bands"}, "bands"), "bands");
  EXPECT_EQ(diagnostics.number(medium, "count", "medium", std::nullopt), 12.0);
  EXPECT_EQ(diagnostics.number(medium, "temperature", "medium", 1.0), std::nullopt);
  EXPECT_EQ(diagnostics.format(),
            "in.yaml:7:10: medium.bands: must be an integer, got \"8.5\" (expected an integer, "
            "e.g. \"8\")\n"
            "in.yaml:8:16: medium.integration: unknown value \"exat\" (did you mean \"exact\"?) "
            "(expected one of exact, bands)\n"
            "in.yaml:2:16: medium.temperature: \"293 K\" is a temperature, expected a number, "
            "e.g. \"0.5\"\n");
}

TEST(Diagnostics, FindKeyNeverInsertsOrThrows) {
  const YAML::Node root = YAML::Load("a: 1\nb: [1, 2]\n");
  EXPECT_FALSE(findKey(root, "zz").IsDefined());
  EXPECT_FALSE(findKey(findKey(root, "a"), "x").IsDefined());   // a scalar
  EXPECT_FALSE(findKey(findKey(root, "b"), "x").IsDefined());   // a list
  EXPECT_FALSE(findKey(findKey(root, "zz"), "x").IsDefined());  // nothing
  EXPECT_EQ(root.size(), 2u);
  EXPECT_EQ(findKey(root, "a").Scalar(), "1");
  EXPECT_EQ(joinKeyPath("", "pair"), "pair");
  EXPECT_EQ(joinKeyPath("pair", "gap_nm"), "pair.gap_nm");
}

class YamlFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("claydem_yaml_diag_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (folder_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path folder_;
};

TEST_F(YamlFileTest, SyntaxErrorsAreReportedWithTheirLine) {
  const std::string path = write("bad.yaml", "a: 1\nb: [1, 2\nc: 3\n");
  Diagnostics diagnostics(path);
  EXPECT_FALSE(loadYamlFile(path, diagnostics).has_value());
  ASSERT_EQ(diagnostics.items().size(), 1u);
  const Diagnostic& item = diagnostics.items()[0];
  EXPECT_EQ(item.line, 3);
  EXPECT_EQ(item.column, 2);
  EXPECT_EQ(item.message, "YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(diagnostics.format(),
            path + ":3:2: YAML syntax error: end of sequence flow not found\n");
}

TEST_F(YamlFileTest, MissingFile) {
  const std::string path = (folder_ / "absent.yaml").string();
  Diagnostics diagnostics(path);
  EXPECT_FALSE(loadYamlFile(path, diagnostics).has_value());
  EXPECT_EQ(diagnostics.format(),
            path + ": cannot open the file (expected a readable YAML file)\n");
}

TEST_F(YamlFileTest, ValidFileLoads) {
  const std::string path = write("ok.yaml", "a: 1\n");
  Diagnostics diagnostics(path);
  const std::optional<YAML::Node> node = loadYamlFile(path, diagnostics);
  ASSERT_TRUE(node.has_value());
  EXPECT_EQ(findKey(*node, "a").Scalar(), "1");
  EXPECT_TRUE(diagnostics.empty());
}

}  // namespace
}  // namespace claydem::engine
