// Convex polygon intersection (SPEC 3: the overlap I), against exact cases and an
// independent chord integration.
#include "geometry/polygon_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/quadrature.hpp"
#include "support/reference_integrals.hpp"

namespace claydem::geometry {
namespace {

SmallPolygon rectangle(double x0, double y0, double x1, double y1) {
  SmallPolygon p;
  p.push({x0, y0});
  p.push({x1, y0});
  p.push({x1, y1});
  p.push({x0, y1});
  return p;
}

SmallPolygon randomConvex(std::mt19937& rng, Vec2 centre, double radius, int n) {
  std::uniform_real_distribution<double> jitter(0.75, 1.0);
  std::uniform_real_distribution<double> phase(0, 2 * M_PI);
  const double start = phase(rng);
  SmallPolygon p;
  // Points on a circle at sorted random angles are in convex position.
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(phase(rng));
  std::sort(angles.begin(), angles.end());
  const double r = radius * jitter(rng);
  for (double a : angles) p.push(centre + r * Vec2(std::cos(a + start), std::sin(a + start)));
  return p;
}

// Exact reference: the overlap's chord length is linear between consecutive abscissae of
// the two polygons' vertices and of their edges' crossings, so Simpson's rule on each such
// interval is exact.
double referenceOverlapArea(const SmallPolygon& a, const SmallPolygon& b) {
  std::vector<double> xs;
  for (int i = 0; i < a.size; ++i) xs.push_back(a[i].x());
  for (int i = 0; i < b.size; ++i) xs.push_back(b[i].x());
  for (int i = 0; i < a.size; ++i) {
    const Vec2 p = a[i], r = a[(i + 1) % a.size] - p;
    for (int j = 0; j < b.size; ++j) {
      const Vec2 q = b[j], s = b[(j + 1) % b.size] - q;
      const double denom = r.x() * s.y() - r.y() * s.x();
      if (denom == 0) continue;
      const Vec2 d = q - p;
      const double t = (d.x() * s.y() - d.y() * s.x()) / denom;
      const double u = (d.x() * r.y() - d.y() * r.x()) / denom;
      if (t >= 0 && t <= 1 && u >= 0 && u <= 1) xs.push_back(p.x() + t * r.x());
    }
  }
  std::sort(xs.begin(), xs.end());
  auto chord = [&](double x) {
    const testing::Chord ca = testing::polygonChord(a, x), cb = testing::polygonChord(b, x);
    return std::max(0.0, std::min(ca.hi, cb.hi) - std::max(ca.lo, cb.lo));
  };
  double sum = 0;
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    const double x0 = xs[k], x1 = xs[k + 1];
    if (x1 <= x0) continue;
    // Evaluate just inside the interval so vertical edges at its ends do not count.
    const double e = 1e-12 * (x1 - x0);
    sum += (x1 - x0) / 6 * (chord(x0 + e) + 4 * chord(0.5 * (x0 + x1)) + chord(x1 - e));
  }
  return sum;
}

TEST(PolygonClip, SpreadOfARectangleAndATriangleIsExact) {
  // A rectangle a x b: covariance diag(a^2, b^2) / 12, for any vertex order.
  SmallPolygon rect;
  for (const Vec2& v : {Vec2(1, 2), Vec2(7, 2), Vec2(7, 6), Vec2(1, 6)}) rect.push(v);
  const PolygonSpread r = polygonSpread(rect);
  EXPECT_NEAR(r.area, 24.0, 1e-12);
  EXPECT_NEAR(r.centroid.x(), 4.0, 1e-12);
  EXPECT_NEAR(r.centroid.y(), 4.0, 1e-12);
  EXPECT_NEAR(r.covariance(0, 0), 36.0 / 12.0, 1e-12);
  EXPECT_NEAR(r.covariance(1, 1), 16.0 / 12.0, 1e-12);
  EXPECT_NEAR(r.covariance(0, 1), 0.0, 1e-12);
  // The right triangle (0,0), (a,0), (0,b): var x = a^2 / 18, cov = -a b / 36.
  SmallPolygon tri;
  for (const Vec2& v : {Vec2(0, 0), Vec2(0, 3), Vec2(6, 0)}) tri.push(v);  // clockwise
  const PolygonSpread t = polygonSpread(tri);
  EXPECT_NEAR(t.area, 9.0, 1e-12);
  EXPECT_NEAR(t.covariance(0, 0), 36.0 / 18.0, 1e-12);
  EXPECT_NEAR(t.covariance(1, 1), 9.0 / 18.0, 1e-12);
  EXPECT_NEAR(t.covariance(0, 1), -18.0 / 36.0, 1e-12);
}

TEST(PolygonClip, RectanglesOverlapExactly) {
  const SmallPolygon i = intersectConvex(rectangle(0, 0, 4, 3), rectangle(1, -1, 6, 2));
  ASSERT_EQ(i.size, 4);
  EXPECT_DOUBLE_EQ(area(i), 3.0 * 2.0);
  EXPECT_NEAR(centroid(i).x(), 2.5, 1e-12);
  EXPECT_NEAR(centroid(i).y(), 1.0, 1e-12);
  EXPECT_GT(signedDoubleArea(i), 0);
}

TEST(PolygonClip, ContainedIdenticalDisjointAndTouching) {
  const SmallPolygon outer = rectangle(-5, -5, 5, 5);
  const SmallPolygon inner = rectangle(-1, -2, 2, 1);
  EXPECT_NEAR(area(intersectConvex(outer, inner)), area(inner), 1e-12);
  EXPECT_NEAR(area(intersectConvex(inner, outer)), area(inner), 1e-12);
  const SmallPolygon same = intersectConvex(outer, outer);
  EXPECT_EQ(same.size, 4);
  EXPECT_NEAR(area(same), 100.0, 1e-12);
  EXPECT_TRUE(intersectConvex(outer, rectangle(6, 6, 8, 8)).empty());
  EXPECT_TRUE(intersectConvex(outer, rectangle(5, -1, 8, 1)).empty());  // shares an edge only
}

TEST(PolygonClip, RandomConvexPolygonsMatchChordIntegration) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> shift(-0.8, 0.8);
  int nonEmpty = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const SmallPolygon a = randomConvex(rng, Vec2::Zero(), 1.0, 3 + trial % 14);
    const SmallPolygon b =
        randomConvex(rng, Vec2(shift(rng), shift(rng)), 0.9, 3 + (trial * 7) % 16);
    const SmallPolygon i = intersectConvex(a, b);
    const double expected = referenceOverlapArea(a, b);
    EXPECT_NEAR(area(i), expected, 1e-9) << trial;
    if (!i.empty()) {
      ++nonEmpty;
      EXPECT_GT(signedDoubleArea(i), 0) << trial;
      EXPECT_LE(i.size, a.size + b.size);
    }
  }
  EXPECT_GT(nonEmpty, 150);
}

TEST(PolygonClip, ClockwiseInputIsReoriented) {
  SmallPolygon p = rectangle(0, 0, 1, 1);
  std::reverse(p.vertices.begin(), p.vertices.begin() + p.size);
  EXPECT_LT(signedDoubleArea(p), 0);
  makeCounterClockwise(p);
  EXPECT_GT(signedDoubleArea(p), 0);
}

}  // namespace
}  // namespace claydem::geometry
