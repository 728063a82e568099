// SPEC 12 files: the state CSV round-trips bit for bit (random quaternions, awkward
// doubles), its parse errors name the line, templates.json is valid JSON with the right
// numbers in metres, and the .vtp holds every prism as 2 + n faces whose vertex order gives
// an outward normal (Newell area vector against the centroid direction) and a closed
// surface; the .pvd lists its entries.
#include "engine/output/state_files.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "engine/observe/observables.hpp"
#include "geometry/templates.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

Configuration randomConfiguration(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> coordinate(-5000.0, 5000.0);
  std::uniform_int_distribution<int> templateId(0, 8);
  Configuration config;
  for (int k = 0; k < n; ++k) {
    config.templateIds.push_back(templateId(rng));
    config.positions.emplace_back(coordinate(rng), coordinate(rng), std::abs(coordinate(rng)));
    config.orientations.push_back(
        Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized());
  }
  config.box.lower = Vec3(-5000.123456789, -5000.0 / 3.0, 0.0);
  config.box.upper = Vec3(5000.0 + 1.0 / 7.0, 5000.1, 9876.54321);
  return config;
}

void expectBitEqual(const Configuration& a, const Configuration& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.templateIds, b.templateIds);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(bits(a.box.lower[axis]), bits(b.box.lower[axis])) << "box lower " << axis;
    EXPECT_EQ(bits(a.box.upper[axis]), bits(b.box.upper[axis])) << "box upper " << axis;
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(bits(a.positions[k][axis]), bits(b.positions[k][axis]))
          << "platelet " << k << " axis " << axis << ": " << a.positions[k][axis] << " vs "
          << b.positions[k][axis];
    }
    EXPECT_EQ(bits(a.orientations[k].w()), bits(b.orientations[k].w())) << k;
    EXPECT_EQ(bits(a.orientations[k].x()), bits(b.orientations[k].x())) << k;
    EXPECT_EQ(bits(a.orientations[k].y()), bits(b.orientations[k].y())) << k;
    EXPECT_EQ(bits(a.orientations[k].z()), bits(b.orientations[k].z())) << k;
  }
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(StateCsv, FormatOfHeaderAndRows) {
  Configuration config;
  config.templateIds = {3};
  config.positions = {Vec3(1234.5, -0.25, 0.0)};
  config.orientations = {Quat::Identity()};
  config.box.lower = Vec3(-1000, -2000, 0);
  config.box.upper = Vec3(1000, 2000, 4000);
  const std::vector<std::string> text = lines(stateCsv(config));
  ASSERT_EQ(text.size(), 3u);
  EXPECT_EQ(text[0],
            "# box_m: -1.0000000000000000e-06 -2.0000000000000000e-06 0 "
            "1.0000000000000000e-06 2.0000000000000000e-06 4.0000000000000000e-06");
  EXPECT_EQ(text[1], "id,template,x_m,y_m,z_m,qw,qx,qy,qz");
  EXPECT_EQ(text[2], "0,3,1.2345000000000000e-06,-2.5000000000000000e-10,0,1,0,0,0");
}

TEST(StateCsv, RoundTripIsBitExact) {
  Configuration config = randomConfiguration(500, 42);
  // Awkward values: signed zero, tiny and huge magnitudes, values next to powers of ten,
  // and the doubles that x / 1e9 * 1e9 does not give back.
  const std::vector<double> awkward = {-0.0,
                                       1e-300,
                                       -4.9406564584124654e-324,
                                       1.7976931348623157e300,
                                       std::nextafter(1000.0, 0.0),
                                       std::nextafter(1000.0, 2000.0),
                                       0.1,
                                       1.0 / 3.0,
                                       123456789.123456789,
                                       -9.999999999999999e-10};
  for (std::size_t i = 0; i < awkward.size(); ++i) config.positions[i].x() = awkward[i];
  int notInvertible = 0;
  for (std::size_t k = 0; k < config.size(); ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      const double x = config.positions[k][axis];
      if (x / units::kMetre * units::kMetre != x) ++notInvertible;
    }
  }
  EXPECT_GT(notInvertible, 0) << "the sample should include naive-conversion failures";

  const std::string text = stateCsv(config);
  const Result<Configuration> parsed = parseStateCsv(text);
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  expectBitEqual(config, parsed.value());
  EXPECT_EQ(stateCsv(parsed.value()), text);
}

TEST(StateCsv, AcceptsCrlfBlankLinesSpacesAndEmptyStates) {
  const std::string text =
      "# box_m: 0 0 0 1e-6 1e-6 2e-6\r\n"
      "\r\n"
      "id, template, x_m, y_m, z_m, qw, qx, qy, qz\r\n"
      "0, 2, 5e-7, +2.5E-7, 1e-6, 1, 0, 0, 0\r\n"
      "1,0,1e-7,1e-7,1.5e-6,0.7071067811865476,0.7071067811865476,0,0\r\n"
      "\r\n";
  const Result<Configuration> parsed = parseStateCsv(text);
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  const Configuration& c = parsed.value();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.templateIds, (std::vector<int>{2, 0}));
  EXPECT_EQ(c.positions[0], Vec3(500, 250, 1000));  // correctly rounded decimal -> nm
  EXPECT_EQ(c.positions[1], Vec3(100, 100, 1500));
  EXPECT_EQ(c.box.upper, Vec3(1000, 1000, 2000));
  EXPECT_EQ(c.orientations[1].x(), 0.7071067811865476);

  const Result<Configuration> empty =
      parseStateCsv(stateCsv(Configuration{{}, {}, {}, Box{Vec3::Zero(), Vec3(1, 2, 3)}}));
  ASSERT_TRUE(empty.ok()) << empty.error();
  EXPECT_EQ(empty.value().size(), 0u);
  EXPECT_EQ(empty.value().box.upper, Vec3(1, 2, 3));
}

TEST(StateCsv, ParseErrorsNameTheLine) {
  const std::string box = "# box_m: 0 0 0 1e-6 1e-6 1e-6\n";
  const std::string header = "id,template,x_m,y_m,z_m,qw,qx,qy,qz\n";
  const std::string row0 = "0,1,1e-7,2e-7,3e-7,1,0,0,0\n";
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"", "state CSV line 1: missing the box line"},
      {header + row0, "state CSV line 1: expected the box line"},
      {"# box: 0 0 0 1 1 1\n" + header, "state CSV line 1: expected the box line"},
      {"# box_m: 0 0 0 1e-6 1e-6\n" + header, "line 1: box_m needs 6 numbers, got 5"},
      {"# box_m: 0 0 0 1e-6 x 1e-6\n" + header, "line 1: box_m value 5: expected a finite"},
      {"# box_m: 0 0 0 1e-6 -1e-6 1e-6\n" + header, "line 1: box_m: upper corner"},
      {box, "state CSV line 2: missing the header"},
      {box + "\n" + "id,template,x,y,z,qw,qx,qy,qz\n", "state CSV line 3: expected the header"},
      {box + header + row0 + "1,1,1e-7,2e-7,3e-7,1,0,0\n",
       "state CSV line 4: expected 9 fields, got 8"},
      {box + header + "0,1,abc,2e-7,3e-7,1,0,0,0\n",
       "state CSV line 3: x_m: expected a finite number, got \"abc\""},
      {box + header + "0,1,1e-7,2e-7,nan,1,0,0,0\n",
       "line 3: z_m: expected a finite number, got \"nan\""},
      {box + header + "0,1,1e-7,2e-7,1e400,1,0,0,0\n", "line 3: z_m: expected a finite number"},
      {box + header + "0,1,1e-7,2e-7,3e-7,1,0,0,0.5x\n", "line 3: qz: expected a finite number"},
      {box + header + row0 + "2,1,1e-7,2e-7,3e-7,1,0,0,0\n", "state CSV line 4: id: expected 1"},
      {box + header + "0,-1,1e-7,2e-7,3e-7,1,0,0,0\n",
       "line 3: template: expected an integer >= 0, got \"-1\""},
      {box + header + "0,1.5,1e-7,2e-7,3e-7,1,0,0,0\n", "line 3: template: expected an integer"},
      {box + header + row0 + "1,1,1e-7,2e-7,3e-7,1,0,0,0.1\n",
       "state CSV line 4: quaternion (qw, qx, qy, qz) must have norm 1"},
  };
  for (const Case& c : cases) {
    const Result<Configuration> parsed = parseStateCsv(c.text);
    ASSERT_FALSE(parsed.ok()) << c.text;
    EXPECT_TRUE(contains(parsed.error(), c.message)) << c.text;
  }
}

// ------------------------------------------------------------------ a minimal JSON reader
struct Json;
using JsonArray = std::vector<Json>;
using JsonObject = std::map<std::string, Json>;
struct Json {
  std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<JsonArray>,
               std::shared_ptr<JsonObject>>
      value;
  const JsonArray& array() const { return *std::get<std::shared_ptr<JsonArray>>(value); }
  const JsonObject& object() const { return *std::get<std::shared_ptr<JsonObject>>(value); }
  double number() const { return std::get<double>(value); }
  const Json& operator[](const std::string& key) const { return object().at(key); }
  const Json& operator[](std::size_t i) const { return array().at(i); }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& text) : s_(text) {}
  Json document() {
    Json j = value();
    skip();
    if (i_ != s_.size()) throw std::runtime_error("trailing text at " + std::to_string(i_));
    return j;
  }

 private:
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void expect(char c) {
    skip();
    if (i_ >= s_.size() || s_[i_] != c) {
      throw std::runtime_error(std::string("expected '") + c + "' at " + std::to_string(i_));
    }
    ++i_;
  }
  bool peek(char c) {
    skip();
    return i_ < s_.size() && s_[i_] == c;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') throw std::runtime_error("escapes not expected");
      out += s_[i_++];
    }
    expect('"');
    return out;
  }
  Json value() {
    skip();
    if (i_ >= s_.size()) throw std::runtime_error("unexpected end");
    if (peek('{')) {
      expect('{');
      auto object = std::make_shared<JsonObject>();
      if (!peek('}')) {
        do {
          const std::string key = string();
          expect(':');
          (*object)[key] = value();
        } while (peek(',') && (expect(','), true));
      }
      expect('}');
      return Json{object};
    }
    if (peek('[')) {
      expect('[');
      auto array = std::make_shared<JsonArray>();
      if (!peek(']')) {
        do {
          array->push_back(value());
        } while (peek(',') && (expect(','), true));
      }
      expect(']');
      return Json{array};
    }
    if (peek('"')) return Json{string()};
    // A JSON number: -?digits(.digits)?([eE][+-]?digits)?
    const std::size_t start = i_;
    if (s_[i_] == '-') ++i_;
    const auto digits = [&] {
      const std::size_t d = i_;
      while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      if (i_ == d) throw std::runtime_error("expected a digit at " + std::to_string(i_));
    };
    digits();
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      digits();
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      digits();
    }
    return Json{std::stod(s_.substr(start, i_ - start))};
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

TEST(TemplatesJson, ParsesWithTheTemplatesInMetres) {
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  const std::string text = templatesJson(templates);
  Json doc;
  ASSERT_NO_THROW(doc = JsonParser(text).document()) << text;
  const JsonArray& list = doc["templates"].array();
  ASSERT_EQ(list.size(), templates.size());
  for (std::size_t id = 0; id < templates.size(); ++id) {
    const Json& t = list[id];
    EXPECT_EQ(t["id"].number(), static_cast<double>(id));
    EXPECT_EQ(t["thickness_m"].number(), 40e-9);
    const JsonArray& polygon = t["polygon_m"].array();
    const auto& vertices = templates[id].polygon().vertices();
    ASSERT_EQ(polygon.size(), vertices.size());
    double area2 = 0;  // shoelace, in m^2
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      ASSERT_EQ(polygon[i].array().size(), 2u);
      const double x = polygon[i][0].number();
      const double y = polygon[i][1].number();
      EXPECT_NEAR(x, vertices[i].x() / units::kMetre, 1e-15 * 1e-6);
      EXPECT_NEAR(y, vertices[i].y() / units::kMetre, 1e-15 * 1e-6);
      const std::size_t j = (i + 1) % vertices.size();
      area2 += x * polygon[j][1].number() - polygon[j][0].number() * y;
    }
    EXPECT_NEAR(0.5 * area2, 0.64e-12, 1e-9 * 0.64e-12) << id;  // 0.64 um^2, counter-clockwise
  }
  // The octagon's first vertex lies on +x (geometry/templates.cpp).
  EXPECT_NEAR(list[0]["polygon_m"][0][1].number(), 0.0, 1e-20);
  EXPECT_GT(list[0]["polygon_m"][0][0].number(), 4e-7);

  Json empty;
  ASSERT_NO_THROW(empty = JsonParser(templatesJson({})).document());
  EXPECT_TRUE(empty["templates"].array().empty());
}

// ----------------------------------------------------------------------- ParaView files
// The text between <tag ... Name="name" ...> and the next </DataArray>, as numbers.
std::vector<double> dataArray(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  if (at == std::string::npos) throw std::runtime_error("no DataArray " + name);
  const std::size_t begin = xml.find('>', at) + 1;
  const std::size_t end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

std::size_t attribute(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find(name + "=\"");
  if (at == std::string::npos) throw std::runtime_error("no attribute " + name);
  return std::stoul(xml.substr(at + name.size() + 2));
}

// A periodic box (box.lateral: periodic): a platelet crossing one side is drawn twice, one
// crossing a corner four times, each image shifted by a period (cell data image = 1); one
// inside the cell once. Without periodicity nothing is repeated.
TEST(ParaviewPolyData, PeriodicImagesOfPlateletsCrossingTheSides) {
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  Configuration config;
  config.box.lower = Vec3::Zero();
  config.box.upper = Vec3(3000.0, 3000.0, 2000.0);
  config.box.periodic = true;
  config.templateIds = {0, 0, 0};
  config.orientations = {Quat::Identity(), Quat::Identity(), Quat::Identity()};
  config.positions = {Vec3(1500.0, 1500.0, 100.0), Vec3(2900.0, 1500.0, 200.0),
                      Vec3(100.0, 2950.0, 300.0)};
  const std::size_t cells = templates[0].edgeCount() + 2, points = 2 * templates[0].edgeCount();
  const std::string xml = paraviewPolyData(templates, config);
  ASSERT_EQ(attribute(xml, "NumberOfPolys"), 7 * cells);
  ASSERT_EQ(attribute(xml, "NumberOfPoints"), 7 * points);
  const std::vector<double> platelet = dataArray(xml, "platelet");
  const std::vector<double> image = dataArray(xml, "image");
  ASSERT_EQ(image.size(), 7 * cells);
  std::vector<int> copies(3, 0), images(3, 0);
  for (std::size_t c = 0; c < image.size(); c += cells) {
    ++copies[static_cast<std::size_t>(platelet[c])];
    images[static_cast<std::size_t>(platelet[c])] += image[c] == 1.0 ? 1 : 0;
  }
  EXPECT_EQ(copies, (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(images, (std::vector<int>{0, 1, 3}));
  // Platelet 1's image lies one period to the left: its points' x are the original's - L.
  const std::vector<double> xyz = dataArray(xml, "Points");
  for (std::size_t p = 0; p < points; ++p) {
    // (ParaView coordinates are written to 9 digits.)
    EXPECT_NEAR(xyz[3 * (2 * points + p)], xyz[3 * (points + p)] - 3000e-9, 1e-14);
    EXPECT_EQ(xyz[3 * (2 * points + p) + 2], xyz[3 * (points + p) + 2]);
  }
  config.box.periodic = false;
  EXPECT_EQ(attribute(paraviewPolyData(templates, config), "NumberOfPolys"), 3 * cells);
}

TEST(ParaviewPolyData, EveryPrismAsOutwardFaces) {
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  const Configuration config = randomConfiguration(12, 7);
  const std::string xml = paraviewPolyData(templates, config);
  EXPECT_TRUE(contains(xml, "<VTKFile type=\"PolyData\""));

  std::size_t expectedPoints = 0, expectedCells = 0;
  for (const int id : config.templateIds) {
    expectedPoints += 2 * templates[id].edgeCount();
    expectedCells += templates[id].edgeCount() + 2;
  }
  ASSERT_EQ(attribute(xml, "NumberOfPoints"), expectedPoints);
  ASSERT_EQ(attribute(xml, "NumberOfPolys"), expectedCells);

  const std::vector<double> points = dataArray(xml, "Points");
  const std::vector<double> connectivity = dataArray(xml, "connectivity");
  const std::vector<double> offsets = dataArray(xml, "offsets");
  const std::vector<double> platelet = dataArray(xml, "platelet");
  const std::vector<double> templateIds = dataArray(xml, "template");
  const std::vector<double> inclination = dataArray(xml, "inclination_deg");
  ASSERT_EQ(points.size(), 3 * expectedPoints);
  ASSERT_EQ(offsets.size(), expectedCells);
  ASSERT_EQ(platelet.size(), expectedCells);
  ASSERT_EQ(templateIds.size(), expectedCells);
  ASSERT_EQ(inclination.size(), expectedCells);
  ASSERT_EQ(connectivity.size(), static_cast<std::size_t>(offsets.back()));

  const auto point = [&](std::size_t i) {
    return Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
  };
  std::vector<Vec3> closure(config.size(), Vec3::Zero());  // sum of area vectors per prism
  std::vector<int> faces(config.size(), 0);
  std::size_t start = 0;
  for (std::size_t c = 0; c < expectedCells; ++c) {
    const std::size_t end = static_cast<std::size_t>(offsets[c]);
    const std::size_t k = static_cast<std::size_t>(platelet[c]);
    ASSERT_LT(k, config.size());
    EXPECT_EQ(templateIds[c], config.templateIds[k]);
    EXPECT_NEAR(inclination[c], inclinationDegrees(config.normal(k)), 1e-6);
    const Vec3 centroid = config.positions[k] / units::kMetre;
    Vec3 area = Vec3::Zero();
    Vec3 faceCentre = Vec3::Zero();
    for (std::size_t v = start; v < end; ++v) {
      const std::size_t next = v + 1 < end ? v + 1 : start;
      const Vec3 a = point(static_cast<std::size_t>(connectivity[v]));
      const Vec3 b = point(static_cast<std::size_t>(connectivity[next]));
      area += 0.5 * (a - centroid).cross(b - centroid);  // Newell, about the centroid
      faceCentre += a;
    }
    faceCentre /= static_cast<double>(end - start);
    const Vec3 outward = faceCentre - centroid;
    EXPECT_GT(area.normalized().dot(outward.normalized()), 0.0) << "cell " << c;
    // Facets are the polygon (0.64 um^2); lateral faces are edge x thickness.
    const std::size_t n = templates[config.templateIds[k]].edgeCount();
    if (end - start == n) {
      EXPECT_NEAR(area.norm(), 0.64e-12, 1e-6 * 0.64e-12) << "cell " << c;
    } else {
      EXPECT_EQ(end - start, 4u) << "cell " << c;
      EXPECT_LT(area.norm(), 0.64e-12 * 0.1) << "cell " << c;
    }
    closure[k] += area;
    ++faces[k];
    start = end;
  }
  for (std::size_t k = 0; k < config.size(); ++k) {
    EXPECT_EQ(faces[k], templates[config.templateIds[k]].edgeCount() + 2) << k;
    EXPECT_LT(closure[k].norm(), 1e-6 * 0.64e-12) << "prism " << k << " not closed";
  }
  // Points are the body-frame vertices placed by the pose, in metres.
  const Vec3 first = config.pose(0).toWorld(templates[config.templateIds[0]].vertices()[0]);
  EXPECT_NEAR((point(0) - first / units::kMetre).norm(), 0.0, 1e-8 * first.norm() / units::kMetre);
}

TEST(ParaviewCollection, ListsEntriesEscaped) {
  const std::string pvd =
      paraviewCollection({{0, "states/sedimentation.vtp"}, {2.5, "states/p_1&2<kPa>.vtp"}});
  EXPECT_TRUE(contains(pvd, "<VTKFile type=\"Collection\""));
  EXPECT_TRUE(contains(pvd,
                       "<DataSet timestep=\"0\" group=\"\" part=\"0\" "
                       "file=\"states/sedimentation.vtp\"/>"));
  EXPECT_TRUE(contains(pvd, "timestep=\"2.5\""));
  EXPECT_TRUE(contains(pvd, "file=\"states/p_1&amp;2&lt;kPa&gt;.vtp\""));
  EXPECT_TRUE(contains(pvd, "</Collection>\n</VTKFile>"));
}

}  // namespace
}  // namespace claydem::engine
