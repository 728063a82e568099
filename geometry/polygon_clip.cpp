#include "geometry/polygon_clip.hpp"

#include <cmath>
#include <utility>

namespace claydem::geometry {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Drops, in place, consecutive vertices closer than `tolerance` and vertices on a straight
// line between their neighbours, which clipping along shared or touching edges produces.
void simplify(SmallPolygon& polygon, double tolerance) {
  if (polygon.size < 3) return;
  const double tol2 = tolerance * tolerance;
  int n = 0;
  for (int i = 0; i < polygon.size; ++i) {
    if (n > 0 && (polygon[i] - polygon[n - 1]).squaredNorm() <= tol2) continue;
    polygon[n++] = polygon[i];
  }
  while (n > 1 && (polygon[0] - polygon[n - 1]).squaredNorm() <= tol2) --n;
  polygon.size = n;
  // Remove collinear vertices (relative to the local edge lengths), repeating until none.
  bool changed = true;
  while (changed && polygon.size >= 3) {
    changed = false;
    int kept = 0;
    const int m = polygon.size;
    for (int i = 0; i < m; ++i) {
      const Vec2& prev = kept > 0 ? polygon[kept - 1] : polygon[m - 1];
      const Vec2& next = polygon[i + 1 < m ? i + 1 : 0];
      const Vec2 a = polygon[i] - prev;
      const Vec2 b = next - polygon[i];
      const double c = cross(a, b);
      if (c * c <= 1e-24 * a.squaredNorm() * b.squaredNorm()) {
        changed = true;
        continue;
      }
      polygon[kept++] = polygon[i];
    }
    polygon.size = kept;
  }
}

// Copies the used part of a polygon (the arrays hold kCapacity vertices).
void copyPolygon(SmallPolygon& to, const SmallPolygon& from) {
  to.size = from.size;
  for (int i = 0; i < from.size; ++i) to[i] = from[i];
}

}  // namespace

double signedDoubleArea(const SmallPolygon& polygon) {
  if (polygon.size == 0) return 0;
  double sum = cross(polygon[polygon.size - 1], polygon[0]);
  for (int i = 0; i + 1 < polygon.size; ++i) sum += cross(polygon[i], polygon[i + 1]);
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

PolygonSpread polygonSpread(const SmallPolygon& polygon) {
  PolygonSpread out;
  out.centroid = centroid(polygon);
  if (polygon.size < 3) return out;
  // A triangle (0, a, b) of area A has int x x^T dA = A / 12 [a a^T + b b^T + (a+b)(a+b)^T];
  // fan from the centroid, so the sum is already central.
  double twiceArea = 0;
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int i = 0; i < polygon.size; ++i) {
    const Vec2 a = polygon[i] - out.centroid;
    const Vec2 b = polygon[i + 1 < polygon.size ? i + 1 : 0] - out.centroid;
    const double w = cross(a, b);
    twiceArea += w;
    const Vec2 s = a + b;
    second += w * (a * a.transpose() + b * b.transpose() + s * s.transpose());
  }
  if (!(std::abs(twiceArea) > 0)) return out;
  out.area = 0.5 * std::abs(twiceArea);
  out.covariance = second / (12.0 * twiceArea);  // (w / 2) / 12 per triangle, over A = w / 2
  return out;
}

void makeCounterClockwise(SmallPolygon& polygon) {
  if (signedDoubleArea(polygon) < 0) {
    for (int i = 0, j = polygon.size - 1; i < j; ++i, --j) std::swap(polygon[i], polygon[j]);
  }
}

SmallPolygon intersectConvex(const SmallPolygon& subject, const SmallPolygon& clip) {
  SmallPolygon result;
  intersectConvex(subject, clip, result);
  return result;
}

void intersectConvex(const SmallPolygon& subject, const SmallPolygon& clip, SmallPolygon& result) {
  SmallPolygon scratch;
  double scale = 0;
  for (int i = 0; i < subject.size; ++i) scale = std::max(scale, subject[i].cwiseAbs().maxCoeff());
  for (int i = 0; i < clip.size; ++i) scale = std::max(scale, clip[i].cwiseAbs().maxCoeff());

  // Ping-pong between two buffers; the first pass reads the subject itself.
  const SmallPolygon* current = &subject;
  SmallPolygon* buffers[2] = {&result, &scratch};
  int target = 0;
  for (int e = 0; e < clip.size && current->size > 0; ++e) {
    const Vec2& a = clip[e];
    const Vec2 edge = clip[e + 1 < clip.size ? e + 1 : 0] - a;
    SmallPolygon& next = *buffers[target];
    next.size = 0;
    // Inside = on the left of the directed edge (counter-clockwise clip polygon). The
    // subject is walked as edges (p, q) from its last vertex round to it again, without an
    // index modulo (an integer division per vertex).
    const int n = current->size;
    const Vec2* p = &(*current)[n - 1];
    double sp = cross(edge, *p - a);
    for (int i = 0; i < n; ++i) {
      const Vec2& q = (*current)[i];
      const double sq = cross(edge, q - a);
      if ((sp >= 0) != (sq >= 0)) next.push(*p + (sp / (sp - sq)) * (q - *p));
      if (sq >= 0) next.push(q);
      p = &q;
      sp = sq;
    }
    current = &next;
    target ^= 1;
  }
  if (current != &result) copyPolygon(result, *current);
  simplify(result, 1e-12 * std::max(scale, 1.0));
  if (result.size < 3 || area(result) <= 1e-24 * std::max(scale * scale, 1.0)) result.size = 0;
}

}  // namespace claydem::geometry
