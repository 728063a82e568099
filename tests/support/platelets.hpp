// Test fixtures: the three irregular platelets A, B, C of the paper's pair figures
// (4, 7 and 5 edges, extent 0.5-0.6 um, thickness 0.06 um; our own shapes, paper Figure 3),
// the same shapes as scenarios/pairs/*.yaml.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include "geometry/prism.hpp"
#include "physics/units.hpp"

namespace claydem::testing {

inline geometry::Prism makePrism(const std::vector<Vec2>& polygonUm, double thicknessNm) {
  std::vector<Vec2> nm;
  for (const Vec2& v : polygonUm) nm.push_back(v * units::kMicrometre);
  auto polygon = geometry::ConvexPolygon::create(nm);
  if (!polygon) throw std::runtime_error(polygon.error());
  auto prism = geometry::Prism::create(polygon.value(), thicknessNm);
  if (!prism) throw std::runtime_error(prism.error());
  return std::move(prism).value();
}

// Vertices in um, counter-clockwise.
inline std::vector<Vec2> polygonA() {
  return {{0.00, 0.00}, {0.55, 0.06}, {0.50, 0.52}, {0.04, 0.46}};
}
inline std::vector<Vec2> polygonB() {
  return {{0.28, 0.00},   {0.17, 0.21},   {-0.05, 0.29}, {-0.25, 0.14},
          {-0.27, -0.09}, {-0.10, -0.26}, {0.15, -0.24}};
}
inline std::vector<Vec2> polygonC() {
  return {{0.27, 0.05}, {0.03, 0.30}, {-0.24, 0.09}, {-0.17, -0.23}, {0.14, -0.25}};
}

inline geometry::Prism plateletA() { return makePrism(polygonA(), 60.0); }
inline geometry::Prism plateletB() { return makePrism(polygonB(), 60.0); }
inline geometry::Prism plateletC() { return makePrism(polygonC(), 60.0); }

}  // namespace claydem::testing
