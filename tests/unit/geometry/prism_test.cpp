// Prism (SPEC 2): thickness validation, body-frame vertices, and the exact mass properties
// against the rectangular box, an independent tetrahedral decomposition, rotation
// covariance and the parallel-axis theorem.
#include "geometry/prism.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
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

ConvexPolygon rectangle(double a, double b, const Vec2& centre) {
  return ConvexPolygon::create({centre + Vec2(-a / 2, -b / 2), centre + Vec2(a / 2, -b / 2),
                                centre + Vec2(a / 2, b / 2), centre + Vec2(-a / 2, b / 2)})
      .value();
}

// Volume and inertia about the origin (unit density) of a solid given as tetrahedra, from
// the exact covariance of a tetrahedron with vertices v0..v3:
//   C = int r r^T dV = (V / 20) (sum_i v_i v_i^T + s s^T),  s = sum_i v_i,
// and I = tr(C) 1 - C. Independent of the prism's polygon-moment formulas.
struct SolidIntegrals {
  double volume = 0;
  Vec3 firstMoment = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

void addTetrahedron(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                    SolidIntegrals& io) {
  const double vol = std::abs((b - a).cross(c - a).dot(d - a)) / 6.0;
  const Vec3 s = a + b + c + d;
  Mat3 cov = a * a.transpose() + b * b.transpose() + c * c.transpose() + d * d.transpose();
  cov += s * s.transpose();
  cov *= vol / 20.0;
  io.volume += vol;
  io.firstMoment += vol * s / 4.0;
  io.inertia += cov.trace() * Mat3::Identity() - cov;
}

// The prism spanned by polygon vertices `poly` (any frame), z from z0 to z1, displaced by
// `shift`: fan triangles from vertex 0, each triangular prism cut into 3 tetrahedra.
SolidIntegrals tetrahedralIntegrals(const std::vector<Vec2>& poly, double z0, double z1,
                                    const Vec3& shift) {
  SolidIntegrals out;
  auto lo = [&](int i) -> Vec3 { return Vec3(poly[i].x(), poly[i].y(), z0) + shift; };
  auto hi = [&](int i) -> Vec3 { return Vec3(poly[i].x(), poly[i].y(), z1) + shift; };
  for (int i = 1; i + 1 < static_cast<int>(poly.size()); ++i) {
    addTetrahedron(lo(0), lo(i), lo(i + 1), hi(0), out);
    addTetrahedron(lo(i), lo(i + 1), hi(0), hi(i), out);
    addTetrahedron(lo(i + 1), hi(0), hi(i), hi(i + 1), out);
  }
  return out;
}

std::vector<Vec2> randomConvex(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> angles(n);
  for (double& a : angles) a = 2 * std::numbers::pi * u(rng);
  std::sort(angles.begin(), angles.end());
  const double ax = 200 + 400 * u(rng), ay = 200 + 400 * u(rng);
  const Vec2 shift(300 * u(rng), -300 * u(rng));
  std::vector<Vec2> v;
  for (double a : angles) v.push_back(shift + Vec2(ax * std::cos(a), ay * std::sin(a)));
  return v;
}

TEST(PrismRejects, BadThickness) {
  const ConvexPolygon p = rectangle(2, 1, Vec2::Zero());
  for (const auto& [t, text] : std::vector<std::pair<double, std::string>>{
           {0.0, "got 0 nm"},
           {-2.5, "got -2.5 nm"},
           {std::numeric_limits<double>::quiet_NaN(), "got nan nm"},
           {std::numeric_limits<double>::infinity(), "got inf nm"}}) {
    const Result<Prism> r = Prism::create(p, t);
    ASSERT_FALSE(r.ok()) << t;
    EXPECT_TRUE(contains(r.error(), "thickness must be finite and > 0"));
    EXPECT_TRUE(contains(r.error(), text));
  }
}

TEST(Prism, BoxVerticesAndMassProperties) {
  const double a = 900, b = 700, t = 40;
  const Prism prism = Prism::create(rectangle(a, b, Vec2(123, -45)), t).value();
  EXPECT_EQ(prism.thickness(), t);
  EXPECT_EQ(prism.halfThickness(), t / 2);
  EXPECT_EQ(prism.edgeCount(), 4);

  // Re-centred polygon; vertices: bottom facet then top facet, same order.
  EXPECT_LT(prism.polygon().centroid().norm(), 1e-10);
  const std::vector<Vec3>& v = prism.vertices();
  ASSERT_EQ(v.size(), 8u);
  for (int i = 0; i < 4; ++i) {
    const Vec2& p = prism.polygon().vertices()[i];
    EXPECT_EQ(v[i], Vec3(p.x(), p.y(), -t / 2));
    EXPECT_EQ(v[i + 4], Vec3(p.x(), p.y(), t / 2));
  }
  EXPECT_LT((v[0] - Vec3(-a / 2, -b / 2, -t / 2)).norm(), 1e-10);

  const MassProperties& m = prism.massProperties();
  const double vol = a * b * t;
  EXPECT_NEAR(m.volume, vol, 1e-12 * vol);
  EXPECT_EQ(m.centroid, Vec3::Zero());
  Mat3 expected = Mat3::Zero();
  expected(0, 0) = vol * (b * b + t * t) / 12;
  expected(1, 1) = vol * (a * a + t * t) / 12;
  expected(2, 2) = vol * (a * a + b * b) / 12;
  EXPECT_LT((m.inertia - expected).norm(), 1e-12 * expected.norm()) << m.inertia;

  // Radii.
  EXPECT_NEAR(prism.equalVolumeSphereRadius(), std::cbrt(3 * vol / (4 * std::numbers::pi)), 1e-12);
  EXPECT_NEAR(prism.equalAreaDiscRadius(), std::sqrt(a * b / std::numbers::pi), 1e-12);
  EXPECT_NEAR(prism.boundingRadius(), 0.5 * std::sqrt(a * a + b * b + t * t), 1e-10);
}

TEST(Prism, RightTrianglePrismProductOfInertia) {
  // Legs a, b along x, y: int (x - xc)(y - yc) dA = -a^2 b^2 / 72, so Ixy = +t a^2 b^2 / 72.
  const double a = 6, b = 3, t = 2;
  const Prism prism =
      Prism::create(ConvexPolygon::create({{0, 0}, {a, 0}, {0, b}}).value(), t).value();
  const Mat3& I = prism.massProperties().inertia;
  const double area = a * b / 2;
  EXPECT_NEAR(I(0, 1), t * a * a * b * b / 72, 1e-12);
  EXPECT_NEAR(I(1, 0), I(0, 1), 0.0);
  EXPECT_NEAR(I(0, 0), t * a * b * b * b / 36 + area * t * t * t / 12, 1e-12);
  EXPECT_NEAR(I(1, 1), t * b * a * a * a / 36 + area * t * t * t / 12, 1e-12);
  EXPECT_NEAR(I(2, 2), t * (a * b * b * b + b * a * a * a) / 36, 1e-12);
  EXPECT_EQ(I(0, 2), 0.0);
  EXPECT_EQ(I(1, 2), 0.0);
}

TEST(Prism, RandomPrismsMatchTetrahedralDecomposition) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<Vec2> poly = randomConvex(rng, 3 + trial % 9);
    const double t = 10 + trial * 5.0;
    const Prism prism = Prism::create(ConvexPolygon::create(poly).value(), t).value();
    // Reference: the solid at its input position, moved so that its centroid is the origin.
    const SolidIntegrals raw = tetrahedralIntegrals(poly, -t / 2, t / 2, Vec3::Zero());
    const Vec3 c = raw.firstMoment / raw.volume;
    const SolidIntegrals ref = tetrahedralIntegrals(poly, -t / 2, t / 2, -c);
    const MassProperties& m = prism.massProperties();
    EXPECT_NEAR(m.volume, ref.volume, 1e-11 * ref.volume) << "trial " << trial;
    EXPECT_LT((ref.firstMoment / ref.volume).norm(), 1e-9);
    EXPECT_LT((m.inertia - ref.inertia).norm(), 1e-10 * ref.inertia.norm())
        << "trial " << trial << "\n"
        << m.inertia << "\nvs\n"
        << ref.inertia;
    // Body-frame vertices match the input shifted by the centroid.
    EXPECT_LT((prism.vertices()[0] - (Vec3(poly[0].x(), poly[0].y(), -t / 2) - c)).norm(), 1e-9);
  }
}

TEST(Prism, InertiaRotatesAsATensor) {
  std::mt19937 rng(99);
  const std::vector<Vec2> poly = randomConvex(rng, 7);
  const double t = 40;
  const Prism base = Prism::create(ConvexPolygon::create(poly).value(), t).value();
  const Mat3& I = base.massProperties().inertia;
  for (double phi : {0.25, 1.3, 3.0, -2.2}) {
    const Mat3 R = Eigen::AngleAxisd(phi, Vec3::UnitZ()).toRotationMatrix();
    std::vector<Vec2> rotated;
    for (const Vec2& p : poly) rotated.push_back((R * Vec3(p.x(), p.y(), 0)).head<2>());
    const Prism turned = Prism::create(ConvexPolygon::create(rotated).value(), t).value();
    const Mat3 expected = R * I * R.transpose();
    EXPECT_LT((turned.massProperties().inertia - expected).norm(), 1e-11 * I.norm()) << phi;
    EXPECT_NEAR(turned.massProperties().volume, base.massProperties().volume,
                1e-12 * base.massProperties().volume);
  }
}

TEST(Prism, ParallelAxisTheorem) {
  // Inertia of the displaced solid about the origin, by tetrahedra, equals
  // I_c + V (|d|^2 1 - d d^T).
  std::mt19937 rng(5);
  const std::vector<Vec2> poly = randomConvex(rng, 6);
  const double t = 25;
  const Prism prism = Prism::create(ConvexPolygon::create(poly).value(), t).value();
  const MassProperties& m = prism.massProperties();
  const Vec3 d(300, -150, 80);
  const SolidIntegrals moved = tetrahedralIntegrals(prism.polygon().vertices(), -t / 2, t / 2, d);
  const Mat3 expected =
      m.inertia + m.volume * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  EXPECT_LT((moved.inertia - expected).norm(), 1e-11 * expected.norm());
  // The central tensor is the smallest: every diagonal entry grows when moved.
  for (int k = 0; k < 3; ++k) EXPECT_GT(moved.inertia(k, k), m.inertia(k, k));
}

TEST(Prism, InertiaIsSymmetricPositiveDefiniteAndObeysTriangleInequality) {
  std::mt19937 rng(31);
  const Prism prism =
      Prism::create(ConvexPolygon::create(randomConvex(rng, 8)).value(), 40).value();
  const Mat3& I = prism.massProperties().inertia;
  EXPECT_EQ(I, I.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  const Vec3 p = eig.eigenvalues();
  EXPECT_GT(p.minCoeff(), 0);
  EXPECT_LE(p(2), p(0) + p(1));
  // Thin plate: the largest principal moment (about the normal) is nearly the sum of the
  // other two, short by 2 A t^3 / 12.
  const double deficit = 2 * prism.polygon().area() * std::pow(40.0, 3) / 12;
  EXPECT_NEAR(p(0) + p(1) - p(2), deficit, 1e-9 * p(2));
}

}  // namespace
}  // namespace claydem::geometry
