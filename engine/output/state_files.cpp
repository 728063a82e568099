// Writers and the reader of SPEC 12's files: templates.json, states/NAME.csv, and ParaView
// PolyData (.vtp) and collection (.pvd) files. Lengths are nm inside, metres in the files;
// the conversion shifts decimal exponents (see state_files.hpp) so that states round-trip
// bit for bit.
#include "engine/output/state_files.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "engine/observe/observables.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

static_assert(units::kMetre == 1e9, "kMetreExponent assumes 1 m = 1e9 nm");
constexpr int kMetreExponent = 9;  // log10(units::kMetre)

constexpr std::string_view kBoxPrefix = "box_m:";
constexpr std::string_view kHeader = "id,template,x_m,y_m,z_m,qw,qx,qy,qz";

// x * 10^shift written with 17 significant digits, exactly (the decimal exponent of x's
// 17-digit representation moves by `shift`; no floating-point arithmetic on x).
std::string formatShifted(double x, int shift) {
  if (x == 0) return std::signbit(x) ? "-0" : "0";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific, 16);
  const std::string_view text(buf, res.ptr - buf);
  const std::size_t e = text.find('e');
  if (e == std::string_view::npos) return std::string(text);  // inf or nan
  int exponent = 0;
  std::from_chars(text.data() + e + 1 + (text[e + 1] == '+'), text.data() + text.size(), exponent);
  exponent += shift;
  std::string out(text.substr(0, e));
  out += exponent < 0 ? "e-" : "e+";
  const int magnitude = std::abs(exponent);
  if (magnitude < 10) out += '0';
  out += std::to_string(magnitude);
  return out;
}

// %.17g: enough digits to read back the same double.
std::string formatExact(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

// %.9g: enough for pictures.
std::string formatShort(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 9);
  return std::string(buf, res.ptr);
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// The decimal number `text` times 10^shift, correctly rounded once; false unless `text` is
// a finite number and nothing else.
bool parseShifted(std::string_view text, int shift, double& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return false;
  std::string_view mantissa = text;
  long exponent = 0;
  const std::size_t e = text.find_first_of("eE");
  if (e != std::string_view::npos) {
    mantissa = text.substr(0, e);
    std::string_view digits = text.substr(e + 1);
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    if (digits.empty() || digits.front() == '+') return false;
    const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
    if (res.ec != std::errc() || res.ptr != digits.data() + digits.size()) return false;
    if (std::abs(exponent) > 100000) return false;
  }
  if (mantissa.empty() || mantissa.find_first_not_of("-0123456789.") != std::string_view::npos) {
    return false;
  }
  const std::string scaled = std::string(mantissa) + "e" + std::to_string(exponent + shift);
  double value = 0;
  const auto res = std::from_chars(scaled.data(), scaled.data() + scaled.size(), value);
  if (res.ec != std::errc() || res.ptr != scaled.data() + scaled.size()) return false;
  if (!std::isfinite(value)) return false;
  out = value;
  return true;
}

bool parseInt(std::string_view text, int& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && res.ec == std::errc() && res.ptr == text.data() + text.size();
}

std::vector<std::string_view> split(std::string_view s, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = s.find(separator, start);
    parts.push_back(s.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::vector<std::string_view> splitWhitespace(std::string_view s) {
  std::vector<std::string_view> parts;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t start = s.find_first_not_of(" \t\r", i);
    if (start == std::string_view::npos) break;
    std::size_t end = s.find_first_of(" \t\r", start);
    if (end == std::string_view::npos) end = s.size();
    parts.push_back(s.substr(start, end - start));
    i = end;
  }
  return parts;
}

const geometry::Prism& templateOf(const std::vector<geometry::Prism>& templates,
                                  const Configuration& config, std::size_t k) {
  const int id = config.templateIds.at(k);
  if (id < 0 || static_cast<std::size_t>(id) >= templates.size()) {
    throw std::out_of_range("platelet " + std::to_string(k) + " has template " +
                            std::to_string(id) + ", but there are " +
                            std::to_string(templates.size()) + " templates");
  }
  return templates[id];
}

// out += every part, without temporaries (and without GCC 12's -Wrestrict false positive on
// "literal" + std::string&&).
template <class... Parts>
void append(std::string& out, const Parts&... parts) {
  (out.append(std::string_view(parts)), ...);
}

std::string xmlEscape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string templatesJson(const std::vector<geometry::Prism>& templates) {
  std::string out = "{\"templates\": [";
  for (std::size_t id = 0; id < templates.size(); ++id) {
    const geometry::Prism& prism = templates[id];
    out += id == 0 ? "\n  " : ",\n  ";
    append(out, "{\"id\": ", std::to_string(id), ", \"polygon_m\": [");
    const auto& vertices = prism.polygon().vertices();
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      if (i > 0) out += ", ";
      append(out, "[", formatShifted(vertices[i].x(), -kMetreExponent), ", ",
             formatShifted(vertices[i].y(), -kMetreExponent), "]");
    }
    append(out, "], \"thickness_m\": ", formatShifted(prism.thickness(), -kMetreExponent), "}");
  }
  out += templates.empty() ? "]}\n" : "\n]}\n";
  return out;
}

std::string stateCsv(const Configuration& config) {
  const auto metres = [](double nm) { return formatShifted(nm, -kMetreExponent); };
  std::string out = "# ";
  out += kBoxPrefix;
  for (int a = 0; a < 3; ++a) append(out, " ", metres(config.box.lower[a]));
  for (int a = 0; a < 3; ++a) append(out, " ", metres(config.box.upper[a]));
  out += "\n";
  out += kHeader;
  out += "\n";
  for (std::size_t k = 0; k < config.size(); ++k) {
    const Vec3& x = config.positions[k];
    const Quat& q = config.orientations[k];
    append(out, std::to_string(k), ",", std::to_string(config.templateIds[k]), ",", metres(x.x()),
           ",", metres(x.y()), ",", metres(x.z()), ",", formatExact(q.w()), ",", formatExact(q.x()),
           ",", formatExact(q.y()), ",", formatExact(q.z()), "\n");
  }
  return out;
}

Result<Configuration> parseStateCsv(const std::string& text) {
  using R = Result<Configuration>;
  const auto fail = [](std::size_t line, const std::string& message) {
    return R::failure("state CSV line " + std::to_string(line) + ": " + message);
  };
  const std::vector<std::string_view> lines = split(text, '\n');
  Configuration config;
  enum class Expect { kBox, kHeader, kRow } expect = Expect::kBox;
  std::size_t lineNumber = 0;
  std::size_t lastContent = 0;  // the last non-blank line
  for (const std::string_view raw : lines) {
    ++lineNumber;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    lastContent = lineNumber;
    if (expect == Expect::kBox) {
      std::string_view rest = line;
      if (rest.front() == '#') rest = trim(rest.substr(1));
      if (line.front() != '#' || rest.substr(0, kBoxPrefix.size()) != kBoxPrefix) {
        return fail(lineNumber,
                    "expected the box line \"# box_m: xmin ymin zmin xmax ymax zmax\", got \"" +
                        std::string(line) + "\"");
      }
      const auto values = splitWhitespace(rest.substr(kBoxPrefix.size()));
      if (values.size() != 6) {
        return fail(lineNumber, "box_m needs 6 numbers, got " + std::to_string(values.size()));
      }
      double box[6];
      for (int a = 0; a < 6; ++a) {
        if (!parseShifted(values[a], kMetreExponent, box[a])) {
          return fail(lineNumber, "box_m value " + std::to_string(a + 1) +
                                      ": expected a finite number, got \"" +
                                      std::string(values[a]) + "\"");
        }
      }
      config.box.lower = Vec3(box[0], box[1], box[2]);
      config.box.upper = Vec3(box[3], box[4], box[5]);
      if (!(config.box.upper.array() > config.box.lower.array()).all()) {
        return fail(lineNumber,
                    "box_m: upper corner must exceed the lower one on every axis, got \"" +
                        std::string(line) + "\"");
      }
      expect = Expect::kHeader;
      continue;
    }
    const std::vector<std::string_view> fields = split(line, ',');
    if (expect == Expect::kHeader) {
      const std::vector<std::string_view> names = split(kHeader, ',');
      bool same = fields.size() == names.size();
      for (std::size_t i = 0; same && i < names.size(); ++i) same = trim(fields[i]) == names[i];
      if (!same) {
        return fail(lineNumber, "expected the header \"" + std::string(kHeader) + "\", got \"" +
                                    std::string(line) + "\"");
      }
      expect = Expect::kRow;
      continue;
    }
    if (fields.size() != 9) {
      return fail(lineNumber, "expected 9 fields, got " + std::to_string(fields.size()));
    }
    int id = 0;
    if (!parseInt(fields[0], id) || id != static_cast<int>(config.size())) {
      return fail(lineNumber, "id: expected " + std::to_string(config.size()) +
                                  " (ids run 0, 1, 2, ... in order), got \"" +
                                  std::string(trim(fields[0])) + "\"");
    }
    int templateId = 0;
    if (!parseInt(fields[1], templateId) || templateId < 0) {
      return fail(lineNumber, "template: expected an integer >= 0, got \"" +
                                  std::string(trim(fields[1])) + "\"");
    }
    static constexpr const char* kNames[] = {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"};
    double v[7];
    for (int i = 0; i < 7; ++i) {
      const int shift = i < 3 ? kMetreExponent : 0;
      if (!parseShifted(fields[2 + i], shift, v[i])) {
        return fail(lineNumber, std::string(kNames[i]) + ": expected a finite number, got \"" +
                                    std::string(trim(fields[2 + i])) + "\"");
      }
    }
    const Quat q(v[3], v[4], v[5], v[6]);
    if (!(std::abs(q.norm() - 1.0) <= 1e-6)) {
      return fail(lineNumber, "quaternion (qw, qx, qy, qz) must have norm 1 (to 1e-6), got " +
                                  formatShort(q.norm()));
    }
    config.templateIds.push_back(templateId);
    config.positions.emplace_back(v[0], v[1], v[2]);
    config.orientations.push_back(q);
  }
  if (expect == Expect::kBox) {
    return fail(lastContent + 1, "missing the box line \"# box_m: xmin ymin zmin xmax ymax zmax\"");
  }
  if (expect == Expect::kHeader) {
    return fail(lastContent + 1, "missing the header \"" + std::string(kHeader) + "\"");
  }
  return R::success(std::move(config));
}

std::string paraviewPolyData(const std::vector<geometry::Prism>& templates,
                             const Configuration& config) {
  // What is drawn: every platelet, and in a periodic box each image of a platelet that
  // crosses a side of the cell, shifted by a period into it (so the cell looks filled).
  struct Drawn {
    std::size_t k;
    Vec3 shift;
  };
  std::vector<Drawn> drawn;
  std::size_t pointCount = 0;
  std::size_t cellCount = 0;
  for (std::size_t k = 0; k < config.size(); ++k) {
    const geometry::Prism& prism = templateOf(templates, config, k);
    std::array<std::vector<double>, 2> shifts{std::vector<double>{0.0}, std::vector<double>{0.0}};
    if (config.box.periodic) {
      const Pose pose = config.pose(k);
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (const Vec3& v : prism.vertices()) {
        lo = lo.cwiseMin(pose.toWorld(v));
        hi = hi.cwiseMax(pose.toWorld(v));
      }
      for (int a = 0; a < 2; ++a) {
        const double period = config.box.upper[a] - config.box.lower[a];
        if (lo[a] < config.box.lower[a]) shifts[a].push_back(period);
        if (hi[a] > config.box.upper[a]) shifts[a].push_back(-period);
      }
    }
    for (const double sx : shifts[0]) {
      for (const double sy : shifts[1]) {
        drawn.push_back({k, Vec3(sx, sy, 0.0)});
        pointCount += 2 * prism.edgeCount();
        cellCount += prism.edgeCount() + 2;
      }
    }
  }

  std::string points, connectivity, offsets, plateletIds, templateIds, inclinations, images;
  std::size_t offset = 0;  // running end of the connectivity list
  std::vector<std::size_t> face;
  const auto addFace = [&](std::size_t k, const std::string& inclination, bool image) {
    for (const std::size_t id : face) append(connectivity, std::to_string(id), " ");
    connectivity.back() = '\n';
    offset += face.size();
    append(offsets, std::to_string(offset), "\n");
    append(plateletIds, std::to_string(k), "\n");
    append(templateIds, std::to_string(config.templateIds[k]), "\n");
    append(inclinations, inclination, "\n");
    images += image ? "1\n" : "0\n";
  };
  std::size_t base = 0;  // first point of the current platelet
  for (const auto& [k, shift] : drawn) {
    const geometry::Prism& prism = templateOf(templates, config, k);
    const Pose pose = config.pose(k);
    const bool image = !shift.isZero();
    for (const Vec3& v : prism.vertices()) {
      const Vec3 world = (pose.toWorld(v) + shift) / units::kMetre;
      append(points, formatShort(world.x()), " ", formatShort(world.y()), " ",
             formatShort(world.z()), "\n");
    }
    const std::string inclination = formatShort(inclinationDegrees(config.normal(k)));
    const std::size_t n = prism.edgeCount();
    // Bottom facet (outward -z): the counter-clockwise polygon reversed.
    face.clear();
    for (std::size_t i = 0; i < n; ++i) face.push_back(base + n - 1 - i);
    addFace(k, inclination, image);
    // Top facet (outward +z): the polygon's own order.
    face.clear();
    for (std::size_t i = 0; i < n; ++i) face.push_back(base + n + i);
    addFace(k, inclination, image);
    // Lateral face of edge i -> j: (e, 0) x (0, 0, t) = t (e_y, -e_x, 0), the outward normal
    // of a counter-clockwise polygon's edge e.
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      face = {base + i, base + j, base + n + j, base + n + i};
      addFace(k, inclination, image);
    }
    base += 2 * n;
  }

  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "<PolyData>\n";
  append(out, "<Piece NumberOfPoints=\"", std::to_string(pointCount),
         "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"",
         std::to_string(cellCount), "\">\n");
  out +=
      "<Points>\n<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
      "format=\"ascii\">\n";
  out += points;
  out += "</DataArray>\n</Points>\n";
  out += "<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  out += connectivity;
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  out += offsets;
  out += "</DataArray>\n</Polys>\n";
  out += "<CellData Scalars=\"platelet\">\n";
  append(out, "<DataArray type=\"Int32\" Name=\"platelet\" format=\"ascii\">\n", plateletIds,
         "</DataArray>\n");
  append(out, "<DataArray type=\"Int32\" Name=\"template\" format=\"ascii\">\n", templateIds,
         "</DataArray>\n");
  append(out, "<DataArray type=\"Float64\" Name=\"inclination_deg\" format=\"ascii\">\n",
         inclinations, "</DataArray>\n");
  append(out, "<DataArray type=\"Int32\" Name=\"image\" format=\"ascii\">\n", images,
         "</DataArray>\n");
  out += "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return out;
}

std::string paraviewCollection(const std::vector<PvdEntry>& entries) {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "<Collection>\n";
  for (const PvdEntry& entry : entries) {
    append(out, "<DataSet timestep=\"", formatExact(entry.time), "\" group=\"\" part=\"0\" file=\"",
           xmlEscape(entry.file), "\"/>\n");
  }
  out += "</Collection>\n</VTKFile>\n";
  return out;
}

Result<std::string> readRunFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))  // not a device or a folder (/dev/zero)
    return Result<std::string>::failure(path + ": not a readable file");
  // A state of 1e6 platelets is ~150 MB; a larger "file" is not a run's (/proc/kcore).
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > (std::uintmax_t{1} << 30))
    return Result<std::string>::failure(path + ": not a run's file (larger than 1 GiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<std::string>::failure(path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return Result<std::string>::success(text.str());
}

Result<Configuration> readStateFile(const std::string& path) {
  const Result<std::string> text = readRunFile(path);
  if (!text) return Result<Configuration>::failure(text.error());
  Result<Configuration> parsed = parseStateCsv(text.value());
  if (!parsed) return Result<Configuration>::failure(path + ": " + parsed.error());
  return parsed;
}

}  // namespace claydem::engine
