#include "geometry/polygon_clip.hpp"

#include <cmath>
#include <utility>

namespace claydem::geometry {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Drops consecutive vertices closer than `tolerance` and vertices on a straight line between
// their neighbours, which clipping along shared or touching edges produces.
void simplify(SmallPolygon& polygon, double tolerance) {
  if (polygon.size < 3) return;
  SmallPolygon out;
  for (int i = 0; i < polygon.size; ++i) {
    const Vec2& v = polygon[i];
    if (out.size > 0 && (v - out[out.size - 1]).squaredNorm() <= tolerance * tolerance) continue;
    out.push(v);
  }
  while (out.size > 1 && (out[0] - out[out.size - 1]).squaredNorm() <= tolerance * tolerance) {
    --out.size;
  }
  // Remove collinear vertices (relative to the local edge lengths).
  bool changed = true;
  while (changed && out.size >= 3) {
    changed = false;
    for (int i = 0; i < out.size; ++i) {
      const Vec2& prev = out[(i + out.size - 1) % out.size];
      const Vec2& next = out[(i + 1) % out.size];
      const Vec2 a = out[i] - prev;
      const Vec2 b = next - out[i];
      if (std::abs(cross(a, b)) <= 1e-12 * a.norm() * b.norm()) {
        for (int k = i; k + 1 < out.size; ++k) out[k] = out[k + 1];
        --out.size;
        changed = true;
        break;
      }
    }
  }
  polygon = out;
}

}  // namespace

double signedDoubleArea(const SmallPolygon& polygon) {
  double sum = 0;
  for (int i = 0; i < polygon.size; ++i) {
    sum += cross(polygon[i], polygon[(i + 1) % polygon.size]);
  }
  return sum;
}

double area(const SmallPolygon& polygon) { return 0.5 * std::abs(signedDoubleArea(polygon)); }

Vec2 centroid(const SmallPolygon& polygon) {
  if (polygon.size == 0) return Vec2::Zero();
  // Shoelace moments about the first vertex, to keep the terms small.
  const Vec2 base = polygon[0];
  double twiceArea = 0;
  Vec2 moment = Vec2::Zero();
  for (int i = 1; i + 1 < polygon.size; ++i) {
    const Vec2 a = polygon[i] - base;
    const Vec2 b = polygon[i + 1] - base;
    const double w = cross(a, b);
    twiceArea += w;
    moment += w * (a + b);
  }
  if (std::abs(twiceArea) <= 0) {
    Vec2 mean = Vec2::Zero();
    for (int i = 0; i < polygon.size; ++i) mean += polygon[i];
    return mean / polygon.size;
  }
  return base + moment / (3.0 * twiceArea);
}

void makeCounterClockwise(SmallPolygon& polygon) {
  if (signedDoubleArea(polygon) < 0) {
    for (int i = 0, j = polygon.size - 1; i < j; ++i, --j) std::swap(polygon[i], polygon[j]);
  }
}

SmallPolygon intersectConvex(const SmallPolygon& subject, const SmallPolygon& clip) {
  SmallPolygon current = subject;
  SmallPolygon next;
  double scale = 0;
  for (int i = 0; i < subject.size; ++i) scale = std::max(scale, subject[i].cwiseAbs().maxCoeff());
  for (int i = 0; i < clip.size; ++i) scale = std::max(scale, clip[i].cwiseAbs().maxCoeff());

  for (int e = 0; e < clip.size && current.size > 0; ++e) {
    const Vec2& a = clip[e];
    const Vec2 edge = clip[(e + 1) % clip.size] - a;
    // Inside = on the left of the directed edge (counter-clockwise clip polygon).
    auto side = [&](const Vec2& p) { return cross(edge, p - a); };
    next.size = 0;
    for (int i = 0; i < current.size; ++i) {
      const Vec2& p = current[i];
      const Vec2& q = current[(i + 1) % current.size];
      const double sp = side(p);
      const double sq = side(q);
      if (sp >= 0) next.push(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double t = sp / (sp - sq);
        next.push(p + t * (q - p));
      }
    }
    std::swap(current, next);
  }
  simplify(current, 1e-12 * std::max(scale, 1.0));
  if (current.size < 3 || area(current) <= 1e-24 * std::max(scale * scale, 1.0)) current.size = 0;
  return current;
}

}  // namespace claydem::geometry
