// ConvexPolygon (SPEC 2): rejection of every degenerate input with a message naming the
// vertex, clockwise -> counter-clockwise, and the exact area integrals against closed forms
// (rectangle, right triangle) and against an independent slicing integration.
#include "geometry/convex_polygon.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace claydem::geometry {
namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

std::string rejection(std::vector<Vec2> v) {
  const Result<ConvexPolygon> r = ConvexPolygon::create(std::move(v));
  EXPECT_FALSE(r.ok());
  return r.error();
}

// Integrals over the polygon computed by slicing along x, independently of the triangle
// fan: the vertical line at x cuts the convex polygon in the chord [ylo(x), yhi(x)], found
// by intersecting the line with every edge. Between consecutive vertex abscissae ylo and
// yhi are linear, so every integrand below is a polynomial of degree <= 3 in x and 3-point
// Gauss-Legendre per piece is exact.
struct SlicedMoments {
  double area = 0;
  Vec2 centroid = Vec2::Zero();
  AreaMoments central;
};

std::pair<double, double> chord(const std::vector<Vec2>& v, double x) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    if ((a.x() - x) * (b.x() - x) > 0 || a.x() == b.x()) continue;
    const double y = a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return {lo, hi};
}

template <class F>
double integrateSlices(const std::vector<Vec2>& v, F f) {
  std::vector<double> xs;
  for (const Vec2& p : v) xs.push_back(p.x());
  std::sort(xs.begin(), xs.end());
  const double g = std::sqrt(3.0 / 5.0);
  const double nodes[3] = {-g, 0.0, g};
  const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double sum = 0;
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    const double half = 0.5 * (xs[k + 1] - xs[k]);
    if (half == 0) continue;
    const double mid = 0.5 * (xs[k + 1] + xs[k]);
    for (int q = 0; q < 3; ++q) {
      const double x = mid + half * nodes[q];
      const auto [lo, hi] = chord(v, x);
      sum += half * weights[q] * f(x, lo, hi);
    }
  }
  return sum;
}

SlicedMoments sliced(const std::vector<Vec2>& v) {
  SlicedMoments m;
  m.area = integrateSlices(v, [](double, double lo, double hi) { return hi - lo; });
  const double mx =
      integrateSlices(v, [](double x, double lo, double hi) { return x * (hi - lo); });
  const double my =
      integrateSlices(v, [](double, double lo, double hi) { return 0.5 * (hi * hi - lo * lo); });
  m.centroid = Vec2(mx / m.area, my / m.area);
  const double cx = m.centroid.x();
  const double cy = m.centroid.y();
  m.central.xx = integrateSlices(
      v, [cx](double x, double lo, double hi) { return (x - cx) * (x - cx) * (hi - lo); });
  m.central.yy = integrateSlices(v, [cy](double, double lo, double hi) {
    return (std::pow(hi - cy, 3) - std::pow(lo - cy, 3)) / 3.0;
  });
  m.central.xy = integrateSlices(v, [cx, cy](double x, double lo, double hi) {
    return (x - cx) * 0.5 * ((hi - cy) * (hi - cy) - (lo - cy) * (lo - cy));
  });
  return m;
}

// Random strictly convex polygon: points at sorted random angles on a rotated, translated
// ellipse (points on an ellipse are always in strictly convex position).
std::vector<Vec2> randomConvex(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> angles(n);
  for (double& a : angles) a = 2 * std::numbers::pi * u(rng);
  std::sort(angles.begin(), angles.end());
  const double ax = 0.5 + 2.0 * u(rng);
  const double ay = 0.5 + 2.0 * u(rng);
  const double rot = 2 * std::numbers::pi * u(rng);
  const Vec2 shift(10 * u(rng) - 5, 10 * u(rng) - 5);
  std::vector<Vec2> v;
  for (double a : angles) {
    const Vec2 e(ax * std::cos(a), ay * std::sin(a));
    v.push_back(shift + Vec2(std::cos(rot) * e.x() - std::sin(rot) * e.y(),
                             std::sin(rot) * e.x() + std::cos(rot) * e.y()));
  }
  return v;
}

double signedArea(const std::vector<Vec2>& v) {
  double s = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    s += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * s;
}

TEST(ConvexPolygonRejects, FewerThanThreeVertices) {
  EXPECT_TRUE(contains(rejection({}), "at least 3 vertices, got 0"));
  EXPECT_TRUE(contains(rejection({{0, 0}, {1, 0}}), "at least 3 vertices, got 2"));
}

TEST(ConvexPolygonRejects, ExactlyRepeatedVertex) {
  const std::string msg = rejection({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_TRUE(contains(msg, "vertex 2 (1, 0) repeats vertex 1 (1, 0)"));
}

TEST(ConvexPolygonRejects, RepeatedVertexWithinRelativeTolerance) {
  // 1e3 nm square; a second vertex 1e-10 nm (1e-13 relative) from vertex 0.
  const std::string msg = rejection({{0, 0}, {1e3, 0}, {1e3, 1e3}, {0, 1e3}, {1e-10, 0}});
  EXPECT_TRUE(contains(msg, "vertex 4 (1e-10, 0) repeats vertex 0 (0, 0)"));
  // The non-adjacent case: the repeat is found whatever the order.
  const std::string msg2 = rejection({{0, 0}, {1, 0}, {1, 1}, {0, 0}, {0, 1}});
  EXPECT_TRUE(contains(msg2, "vertex 3 (0, 0) repeats vertex 0 (0, 0)"));
}

TEST(ConvexPolygonRejects, NonFiniteCoordinate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(contains(rejection({{0, 0}, {1, 0}, {nan, 1}}), "non-finite coordinate at vertex 2"));
  EXPECT_TRUE(contains(rejection({{0, 0}, {1, -inf}, {0, 1}}), "vertex 1 (1, -inf)"));
}

TEST(ConvexPolygonRejects, CollinearConsecutiveVertices) {
  const std::string msg = rejection({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_TRUE(contains(msg, "collinear consecutive vertices at vertex 1 (0.5, 0)"));
  // Zero-area degenerate triangle: every vertex is collinear with its neighbours.
  EXPECT_TRUE(contains(rejection({{0, 0}, {1, 0}, {2, 0}}), "collinear"));
  // Nearly collinear, |sin| = 1e-14 < 1e-12: still rejected.
  EXPECT_TRUE(contains(rejection({{0, 0}, {1, 1e-14}, {2, 0}, {1, 1}}), "at vertex 1"));
}

TEST(ConvexPolygonRejects, ReflexVertexNamesInputIndex) {
  const std::vector<Vec2> ccw = {{0, 0}, {1, 0}, {1, 1}, {0.4, 0.1}, {0, 1}};
  EXPECT_TRUE(contains(rejection(ccw), "polygon is not strictly convex at vertex 3 (0.4, 0.1)"));
  // Clockwise input: the index refers to the caller's order, not the reversed one.
  std::vector<Vec2> cw(ccw.rbegin(), ccw.rend());
  EXPECT_TRUE(contains(rejection(cw), "not strictly convex at vertex 1 (0.4, 0.1)"));
}

TEST(ConvexPolygonRejects, BowTieAndStar) {
  // Self-intersecting with zero signed area: turns alternate in sign.
  EXPECT_TRUE(
      contains(rejection({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), "not strictly convex at vertex"));
  // Pentagram: every turn has the same sign but the boundary winds twice.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * std::numbers::pi * (2 * k % 5) / 5.0;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  const std::string msg = rejection(star);
  EXPECT_TRUE(contains(msg, "not strictly convex at vertex"));
  EXPECT_TRUE(contains(msg, "winds more than once"));
}

TEST(ConvexPolygon, AcceptsClockwiseAndReversesIt) {
  const std::vector<Vec2> cw = {{0, 0}, {0, 2}, {3, 2}, {3, 0}};
  ASSERT_LT(signedArea(cw), 0);
  const Result<ConvexPolygon> r = ConvexPolygon::create(cw);
  ASSERT_TRUE(r.ok()) << r.error();
  const std::vector<Vec2>& v = r.value().vertices();
  ASSERT_EQ(v.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[i], cw[3 - i]);
  EXPECT_DOUBLE_EQ(signedArea(v), 6.0);
  EXPECT_DOUBLE_EQ(r.value().area(), 6.0);
  // Counter-clockwise input is kept as given.
  const std::vector<Vec2> ccw(cw.rbegin(), cw.rend());
  EXPECT_EQ(ConvexPolygon::create(ccw).value().vertices(), ccw);
}

TEST(ConvexPolygon, RectangleExactIntegrals) {
  const double a = 3.0, b = 1.25;  // sides along x and y
  const Vec2 c(7.5, -2.0);
  const ConvexPolygon p = ConvexPolygon::create({c + Vec2(-a / 2, -b / 2), c + Vec2(a / 2, -b / 2),
                                                 c + Vec2(a / 2, b / 2), c + Vec2(-a / 2, b / 2)})
                              .value();
  EXPECT_NEAR(p.area(), a * b, 1e-14);
  EXPECT_NEAR(p.centroid().x(), c.x(), 1e-14);
  EXPECT_NEAR(p.centroid().y(), c.y(), 1e-14);
  const AreaMoments m = p.centralMoments();
  EXPECT_NEAR(m.xx, b * a * a * a / 12, 1e-13);
  EXPECT_NEAR(m.yy, a * b * b * b / 12, 1e-13);
  EXPECT_NEAR(m.xy, 0.0, 1e-13);
  EXPECT_NEAR(p.perimeter(), 2 * (a + b), 1e-14);
  EXPECT_NEAR(p.meanEdgeLength(), (a + b) / 2, 1e-14);
}

TEST(ConvexPolygon, RightTriangleExactIntegrals) {
  // Legs a along x, b along y, right angle at the origin.
  const double a = 4.0, b = 1.5;
  const ConvexPolygon p = ConvexPolygon::create({{0, 0}, {a, 0}, {0, b}}).value();
  EXPECT_NEAR(p.area(), a * b / 2, 1e-14);
  EXPECT_NEAR(p.centroid().x(), a / 3, 1e-14);
  EXPECT_NEAR(p.centroid().y(), b / 3, 1e-14);
  const AreaMoments m = p.centralMoments();
  EXPECT_NEAR(m.xx, b * a * a * a / 36, 1e-13);
  EXPECT_NEAR(m.yy, a * b * b * b / 36, 1e-13);
  EXPECT_NEAR(m.xy, -a * a * b * b / 72, 1e-13);
  EXPECT_NEAR(p.perimeter(), a + b + std::hypot(a, b), 1e-14);
}

TEST(ConvexPolygon, RandomPolygonsMatchSlicingIntegration) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 25; ++trial) {
    const std::vector<Vec2> v = randomConvex(rng, 3 + trial % 10);
    const Result<ConvexPolygon> r = ConvexPolygon::create(v);
    ASSERT_TRUE(r.ok()) << r.error();
    const ConvexPolygon& p = r.value();
    const SlicedMoments ref = sliced(v);
    const double size = std::sqrt(ref.area);
    const double m4 = ref.central.xx + ref.central.yy;  // scale of the second moments
    EXPECT_NEAR(p.area(), ref.area, 1e-10 * ref.area) << "trial " << trial;
    EXPECT_NEAR(p.centroid().x(), ref.centroid.x(), 1e-10 * size) << "trial " << trial;
    EXPECT_NEAR(p.centroid().y(), ref.centroid.y(), 1e-10 * size) << "trial " << trial;
    const AreaMoments m = p.centralMoments();
    EXPECT_NEAR(m.xx, ref.central.xx, 1e-10 * m4) << "trial " << trial;
    EXPECT_NEAR(m.yy, ref.central.yy, 1e-10 * m4) << "trial " << trial;
    EXPECT_NEAR(m.xy, ref.central.xy, 1e-10 * m4) << "trial " << trial;
  }
}

TEST(ConvexPolygon, SecondMomentsRotateAsATensor) {
  std::mt19937 rng(7);
  const std::vector<Vec2> v = randomConvex(rng, 9);
  const ConvexPolygon p = ConvexPolygon::create(v).value();
  const AreaMoments m = p.centralMoments();
  Eigen::Matrix2d s;
  s << m.xx, m.xy, m.xy, m.yy;
  for (double phi : {0.3, 1.0, 2.5, -0.7}) {
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(phi).toRotationMatrix();
    std::vector<Vec2> rotated;
    for (const Vec2& q : v) rotated.push_back(rot * q);
    const ConvexPolygon pr = ConvexPolygon::create(rotated).value();
    const AreaMoments mr = pr.centralMoments();
    const Eigen::Matrix2d expected = rot * s * rot.transpose();
    const double scale = s.trace();
    EXPECT_NEAR(mr.xx, expected(0, 0), 1e-12 * scale);
    EXPECT_NEAR(mr.yy, expected(1, 1), 1e-12 * scale);
    EXPECT_NEAR(mr.xy, expected(0, 1), 1e-12 * scale);
    EXPECT_NEAR(pr.area(), p.area(), 1e-12 * p.area());
    EXPECT_LT((pr.centroid() - rot * p.centroid()).norm(), 1e-12);
  }
}

TEST(ConvexPolygon, RecentredAndScaled) {
  const ConvexPolygon p = ConvexPolygon::create({{10, 10}, {14, 10}, {10, 13}}).value();
  const ConvexPolygon c = p.recentred();
  EXPECT_LT(c.centroid().norm(), 1e-14);
  EXPECT_NEAR(c.area(), 6.0, 1e-14);
  EXPECT_NEAR(c.centralMoments().xy, p.centralMoments().xy, 1e-13);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT((c.vertices()[i] - (p.vertices()[i] - p.centroid())).norm(), 1e-14);

  // Scaling about the origin: area by sx sy, int x^2 dA by sx^3 sy, int x y dA by sx^2 sy^2.
  const double sx = 2.0, sy = 0.5;
  const ConvexPolygon s = c.scaled(sx, sy);
  EXPECT_NEAR(s.area(), 6.0 * sx * sy, 1e-13);
  EXPECT_NEAR(s.centralMoments().xx, c.centralMoments().xx * sx * sx * sx * sy, 1e-12);
  EXPECT_NEAR(s.centralMoments().yy, c.centralMoments().yy * sx * sy * sy * sy, 1e-12);
  EXPECT_NEAR(s.centralMoments().xy, c.centralMoments().xy * sx * sx * sy * sy, 1e-12);

  // A reflection keeps the polygon counter-clockwise with positive area.
  const ConvexPolygon m = c.scaled(-1.0, 1.0);
  EXPECT_GT(signedArea(m.vertices()), 0);
  EXPECT_NEAR(m.area(), 6.0, 1e-13);
  EXPECT_NEAR(m.centralMoments().xy, -c.centralMoments().xy, 1e-13);
  EXPECT_THROW(c.scaled(0.0, 1.0), std::invalid_argument);
}

TEST(ConvexPolygon, FarFromOriginKeepsPrecision) {
  // A 1 nm square 1e6 nm from the origin: origin-based shoelace sums would lose ~12 digits.
  const Vec2 o(1e6, -1e6);
  const ConvexPolygon p =
      ConvexPolygon::create({o, o + Vec2(1, 0), o + Vec2(1, 1), o + Vec2(0, 1)}).value();
  EXPECT_NEAR(p.area(), 1.0, 1e-9);
  EXPECT_NEAR(p.centroid().x(), 1e6 + 0.5, 1e-9);
  EXPECT_NEAR(p.centroid().y(), -1e6 + 0.5, 1e-9);
  EXPECT_NEAR(p.centralMoments().xx, 1.0 / 12, 1e-9);
}

}  // namespace
}  // namespace claydem::geometry
