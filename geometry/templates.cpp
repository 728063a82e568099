// The paper's nine platelet templates (paper 2.4, Figure 10; SPEC 2). The base shape is the
// regular octagon through the 8 points at angles 2 pi k / 8 on the unit circle (first point
// on +x). Its x- and y-extents are both 2 (vertices on both axes), so a stretch by s along
// one axis gives extent ratio exactly s: the aspect ratio. Each stretched octagon is then
// scaled uniformly to the requested area (which keeps the aspect ratio) and extruded.
#include "geometry/templates.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace claydem::geometry {
namespace {

constexpr int kTemplateCount = 9;
// Aspect ratio (long extent / short extent) per id; ids 1-4 stretch x, ids 5-8 stretch y.
constexpr std::array<double, kTemplateCount> kAspectRatio = {1.0, 1.1, 1.2, 1.3, 1.4,
                                                             1.1, 1.2, 1.3, 1.4};

}  // namespace

double paperTemplateAspectRatio(int id) {
  if (id < 0 || id >= kTemplateCount) {
    throw std::out_of_range("paper template id must be in [0, 8], got " + std::to_string(id));
  }
  return kAspectRatio[id];
}

ConvexPolygon unitOctagon() {
  std::vector<Vec2> circle;
  for (int k = 0; k < 8; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 8.0;
    circle.emplace_back(std::cos(angle), std::sin(angle));
  }
  return ConvexPolygon::create(circle).value();
}

std::vector<Prism> paperTemplates(const TemplateSpec& spec) {
  if (!(std::isfinite(spec.area) && spec.area > 0)) {
    throw std::invalid_argument("template area must be finite and > 0 nm^2, got " +
                                std::to_string(spec.area));
  }
  const ConvexPolygon octagon = unitOctagon();

  std::vector<Prism> out;
  out.reserve(kTemplateCount);
  for (int id = 0; id < kTemplateCount; ++id) {
    const double s = kAspectRatio[id];
    const bool alongY = id >= 5;
    const ConvexPolygon stretched = alongY ? octagon.scaled(1.0, s) : octagon.scaled(s, 1.0);
    const double k = std::sqrt(spec.area / stretched.area());
    Result<Prism> prism = Prism::create(stretched.scaled(k, k), spec.thickness);
    if (!prism)
      throw std::invalid_argument("paper template " + std::to_string(id) + ": " + prism.error());
    out.push_back(std::move(prism).value());
  }
  return out;
}

}  // namespace claydem::geometry
