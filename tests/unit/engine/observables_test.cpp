// Observables of SPEC 11 against exact values: the fabric tensor and index (Eq. 20) of
// parallel, orthogonal and random normals, the inclination histogram, the void ratio of a
// known box, coordination counts (Eq. 19), the Love-Weber stress of a two-body column, the
// void index of a synthetic curve (Eq. 17), Burland's ICL (Eq. 18) and C_c of a straight line.
#include "engine/observe/observables.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "geometry/templates.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

constexpr double kDeg = units::kDegree;

// A unit quaternion whose body z axis maps to `normal` (shortest rotation).
Quat facing(const Vec3& normal) { return Quat::FromTwoVectors(Vec3::UnitZ(), normal.normalized()); }

Configuration withOrientations(const std::vector<Quat>& orientations) {
  Configuration config;
  for (const Quat& q : orientations) {
    config.templateIds.push_back(0);
    config.positions.push_back(Vec3::Zero());
    config.orientations.push_back(q);
  }
  config.box.upper = Vec3(1000, 1000, 1000);
  return config;
}

TEST(FabricTensor, AllParallelIsDiagZZAndIndexOne) {
  const Configuration config = withOrientations(std::vector<Quat>(7, Quat::Identity()));
  const Mat3 fabric = fabricTensor(config);
  Mat3 expected = Mat3::Zero();
  expected(2, 2) = 1.0;
  EXPECT_EQ(fabric, expected);
  EXPECT_NEAR(fabricIndex(fabric), 1.0, 1e-15);
}

TEST(FabricTensor, FlippedNormalsCountTheSame) {
  // Half the platelets turned upside down (pi about x): n = -z.
  const Quat flipped(0, 1, 0, 0);
  const Configuration config =
      withOrientations({Quat::Identity(), flipped, flipped, Quat::Identity(), flipped});
  const Mat3 fabric = fabricTensor(config);
  EXPECT_NEAR(fabric(2, 2), 1.0, 1e-15);
  EXPECT_NEAR((fabric - Vec3::UnitZ() * Vec3::UnitZ().transpose()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(fabricIndex(fabric), 1.0, 1e-15);
}

TEST(FabricTensor, ParallelTiltedNormalsStillGiveOne) {
  const Vec3 n = Vec3(0.3, -0.8, 0.52).normalized();
  const Configuration config = withOrientations({facing(n), facing(-n), facing(n)});
  const Mat3 fabric = fabricTensor(config);
  EXPECT_NEAR((fabric - n * n.transpose()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(fabric.trace(), 1.0, 1e-15);
  EXPECT_NEAR(fabricIndex(fabric), 1.0, 1e-14);
}

TEST(FabricTensor, ThreeOrthogonalNormalsAreIsotropic) {
  const Configuration config =
      withOrientations({facing(Vec3::UnitX()), facing(Vec3::UnitY()), Quat::Identity()});
  const Mat3 fabric = fabricTensor(config);
  EXPECT_NEAR((fabric - Mat3::Identity() / 3.0).norm(), 0.0, 1e-15);
  EXPECT_NEAR(fabricIndex(fabric), 0.0, 1e-7);  // sqrt of a round-off sized J2
  EXPECT_EQ(fabricIndex(Mat3::Identity() / 3.0), 0.0);
}

TEST(FabricTensor, RandomUniformOrientationsGiveSmallIndex) {
  std::mt19937_64 rng(20210917);
  std::normal_distribution<double> gauss;
  for (const int n : {2000, 20000}) {
    std::vector<Quat> qs;
    for (int k = 0; k < n; ++k) {
      qs.push_back(Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized());
    }
    const Mat3 fabric = fabricTensor(withOrientations(qs));
    EXPECT_NEAR(fabric.trace(), 1.0, 1e-12);
    EXPECT_NEAR((fabric - fabric.transpose()).norm(), 0.0, 1e-15);
    // Deviator entries fluctuate like sqrt(4/45 / N): I_F ~ 1 / sqrt(N).
    EXPECT_LT(fabricIndex(fabric), 4.0 / std::sqrt(static_cast<double>(n))) << n;
  }
}

TEST(FabricTensor, EmptyConfigurationIsZero) {
  EXPECT_EQ(fabricTensor(Configuration{}), Mat3::Zero());
}

TEST(Inclination, DegreesAndHistogramBins) {
  EXPECT_EQ(inclinationDegrees(Vec3::UnitZ()), 0.0);
  EXPECT_EQ(inclinationDegrees(-Vec3::UnitZ()), 0.0);
  EXPECT_NEAR(inclinationDegrees(Vec3(1, 0, 0)), 90.0, 1e-12);
  EXPECT_NEAR(inclinationDegrees(Vec3(2, 0, 2)), 45.0, 1e-12);  // not normalised
  EXPECT_NEAR(inclinationDegrees(Vec3(0, 1, -1)), 45.0, 1e-12);

  std::vector<Quat> qs;
  for (const double deg : {0.0, 5.0, 9.5, 15.0, 45.0, 135.0, 71.0, 89.9, 90.0, 180.0}) {
    qs.push_back(Quat(Eigen::AngleAxisd(deg * kDeg, Vec3::UnitY())));
  }
  // 135 deg and 180 deg are 45 deg and 0 deg (n ~ -n).
  const std::array<int, 9> expected = {4, 1, 0, 0, 2, 0, 0, 1, 2};
  EXPECT_EQ(inclinationHistogram(withOrientations(qs)), expected);
}

TEST(VoidRatio, KnownBox) {
  EXPECT_EQ(voidRatio(3.0, 1.0), 2.0);
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  Configuration config;
  for (int k = 0; k < 10; ++k) {
    config.templateIds.push_back(k % 9);
    config.positions.push_back(Vec3(100.0 * k, 0, 0));
    config.orientations.push_back(Quat::Identity());
  }
  config.box.lower = Vec3(-1000, -500, 0);
  config.box.upper = Vec3(1000, 1500, 1280);  // 5.12e9 nm^3
  const double solid = 10 * 0.64e6 * 40.0;    // 2.56e8 nm^3
  EXPECT_NEAR(solidVolume(templates, config), solid, 1e-11 * solid);
  EXPECT_NEAR(voidRatio(templates, config), 19.0, 1e-10);

  config.templateIds[3] = 9;
  EXPECT_THROW(solidVolume(templates, config), std::out_of_range);
}

PairSample pair(double thetaDeg, bool interacting, bool contact) {
  PairSample p;
  p.theta = thetaDeg * kDeg;
  p.interacting = interacting;
  p.contact = contact;
  return p;
}

TEST(Coordination, CountsByTypeAndContact) {
  const std::vector<PairSample> pairs = {
      pair(0.0, true, true),    // face-to-face, contact
      pair(9.9, true, false),   // face-to-face
      pair(10.0, true, false),  // other (boundary)
      pair(45.0, true, true),   // other, contact
      pair(70.0, true, false),  // other (boundary)
      pair(70.1, true, false),  // edge-to-face
      pair(90.0, false, true),  // contact implies interacting: edge-to-face
      pair(3.0, false, false),  // neither: not counted
      pair(80.0, false, false),
  };
  const CoordinationCounts c = coordination(pairs, 10);
  EXPECT_EQ(c.interacting, 7);
  EXPECT_EQ(c.contacts, 3);
  EXPECT_EQ(c.faceToFace, 2);
  EXPECT_EQ(c.edgeToFace, 2);
  EXPECT_EQ(c.other, 3);
  EXPECT_DOUBLE_EQ(c.cn, 1.4);
  EXPECT_DOUBLE_EQ(c.cnContact, 0.6);

  const CoordinationCounts none = coordination({}, 0);
  EXPECT_EQ(none.interacting, 0);
  EXPECT_EQ(none.cn, 0.0);
  EXPECT_EQ(none.cnContact, 0.0);
}

// Two platelets stacked in a box of cross-section A and height H, loaded by the top wall
// with F: floor -> lower body +F, lower -> upper +F (repulsive), top wall -> upper -F.
// The Love-Weber stress is then exactly F / A on zz and zero elsewhere.
TEST(ContactStress, TwoBodyColumnEqualsForceOverArea) {
  const double side = 900.0;   // nm
  const double height = 95.0;  // nm
  const double force = 250.0;  // pN
  const Vec3 lower(10, -20, 20);
  const Vec3 upper(15, -18, 65);

  PairSample p;
  p.body1 = 1;  // upper
  p.body2 = 0;  // lower
  p.interacting = p.contact = true;
  p.force1 = Vec3(0, 0, force);
  p.branch = upper - lower;

  WallSample floor;
  floor.body = 0;
  floor.wall = 4;
  floor.force = Vec3(0, 0, force);
  floor.point = Vec3(lower.x() + 30, lower.y() - 40, 0);
  floor.centroid = lower;

  WallSample top;
  top.body = 1;
  top.wall = 5;
  top.force = Vec3(0, 0, -force);
  top.point = Vec3(upper.x() - 50, upper.y() + 10, height);
  top.centroid = upper;

  const double volume = side * side * height;
  const Mat3 sigma = contactStress({p}, {floor, top}, volume);
  // Off-vertical lever arms give xz/yz entries; they cancel between the walls only if the
  // points line up, so check zz, the vertical column's force balance and the zero rows.
  EXPECT_NEAR(sigma(2, 2), force / (side * side), 1e-15);
  EXPECT_GT(sigma(2, 2), 0.0);  // compression positive
  EXPECT_EQ(sigma.row(0).norm(), 0.0);
  EXPECT_EQ(sigma.row(1).norm(), 0.0);

  // Contact points straight below/above the centroids: a purely vertical stress.
  floor.point = Vec3(lower.x(), lower.y(), 0);
  top.point = Vec3(upper.x(), upper.y(), height);
  p.branch = Vec3(0, 0, upper.z() - lower.z());
  const Mat3 column = contactStress({p}, {floor, top}, volume);
  Mat3 expected = Mat3::Zero();
  expected(2, 2) = force / (side * side);
  EXPECT_NEAR((column - expected).norm(), 0.0, 1e-15);
  // pN / nm^2 is MPa: 250 pN on 0.81 um^2 is 3.09e-4 MPa.
  EXPECT_NEAR(column(2, 2), 250e-12 / 0.81e-12 * 1e-6, 1e-15);
}

TEST(ContactStress, RepulsivePairGivesPositiveDiagonal) {
  PairSample p;
  p.branch = Vec3(30, -40, 12);
  p.force1 = 2.5 * p.branch;
  const Mat3 sigma = contactStress({p}, {}, 1000.0);
  for (int a = 0; a < 3; ++a) EXPECT_GT(sigma(a, a), 0.0);
  EXPECT_NEAR((sigma - 2.5 * p.branch * p.branch.transpose() / 1000.0).norm(), 0.0, 1e-12);
  // An attractive pair is tensile.
  p.force1 = -p.force1;
  EXPECT_LT(contactStress({p}, {}, 1000.0)(0, 0), 0.0);
}

// e = 2 - 0.5 log10(p / 0.1 MPa): e100 = 2, e1000 = 1.5, Iv = -log10(p / 0.1 MPa).
double lineE(double p) { return 2.0 - 0.5 * std::log10(p / 0.1); }

TEST(VoidIndex, InterpolationIsLogLinearAndNaNOutside) {
  const std::vector<CurvePoint> curve = {{1.0, 1.0}, {0.1, 2.0}, {0.0, 7.0}, {10.0, 0.2}};
  EXPECT_EQ(interpolateVoidRatio(curve, 0.1), 2.0);
  EXPECT_EQ(interpolateVoidRatio(curve, 1.0), 1.0);
  EXPECT_EQ(interpolateVoidRatio(curve, 10.0), 0.2);
  EXPECT_NEAR(interpolateVoidRatio(curve, std::sqrt(0.1)), 1.5, 1e-14);
  EXPECT_NEAR(interpolateVoidRatio(curve, std::pow(10.0, 0.25)), 1.0 - 0.8 * 0.25, 1e-14);
  EXPECT_TRUE(std::isnan(interpolateVoidRatio(curve, 0.0999)));  // p = 0 is ignored
  EXPECT_TRUE(std::isnan(interpolateVoidRatio(curve, 10.01)));
  EXPECT_TRUE(std::isnan(interpolateVoidRatio(curve, -1.0)));
  EXPECT_TRUE(std::isnan(interpolateVoidRatio({}, 1.0)));
  // Round-off in a stress level still reaches the end point.
  EXPECT_EQ(interpolateVoidRatio(curve, std::nextafter(10.0, 11.0)), 0.2);
  EXPECT_EQ(interpolateVoidRatio(curve, std::nextafter(0.1, 0.0)), 2.0);
}

TEST(VoidIndex, SyntheticCurve) {
  // Stress levels 4 per decade from 10 kPa to 10 MPa, given out of order.
  std::vector<CurvePoint> curve;
  for (int k = 12; k >= 0; --k) {
    const double p = 0.01 * std::pow(10.0, k / 4.0);
    curve.push_back({p, lineE(p)});
  }
  const std::vector<double> iv = voidIndex(curve);
  ASSERT_EQ(iv.size(), curve.size());
  for (std::size_t k = 0; k < curve.size(); ++k) {
    EXPECT_NEAR(iv[k], -std::log10(curve[k].pressure / 0.1), 1e-12) << curve[k].pressure;
  }

  // Off-level points: e100 and e1000 come from interpolation, exact on a straight line.
  const std::vector<CurvePoint> sparse = {
      {0.05, lineE(0.05)}, {0.2, lineE(0.2)}, {0.7, lineE(0.7)}, {3.0, lineE(3.0)}};
  const std::vector<double> ivSparse = voidIndex(sparse);
  for (std::size_t k = 0; k < sparse.size(); ++k) {
    EXPECT_NEAR(ivSparse[k], -std::log10(sparse[k].pressure / 0.1), 1e-12);
  }

  // Not reaching 1 MPa: all NaN.
  const std::vector<double> partial = voidIndex({{0.01, 3.0}, {0.1, 2.0}, {0.5, 1.7}});
  ASSERT_EQ(partial.size(), 3u);
  for (const double v : partial) EXPECT_TRUE(std::isnan(v));
}

TEST(BurlandIcl, KnownValues) {
  // x = log10(p / kPa): the ICL passes through Iv = 0 at 100 kPa and -1 at 1000 kPa.
  EXPECT_NEAR(burlandIcl(0.1), 0.0, 1e-12);
  EXPECT_NEAR(burlandIcl(1.0), -1.0, 1e-12);
  EXPECT_NEAR(burlandIcl(0.001), 2.45, 1e-12);                 // 1 kPa: x = 0
  EXPECT_NEAR(burlandIcl(0.01), 2.45 - 1.285 + 0.015, 1e-12);  // 10 kPa: x = 1
  EXPECT_NEAR(burlandIcl(10.0), 2.45 - 1.285 * 4 + 0.015 * 64, 1e-12);
}

TEST(CompressionIndex, StraightLineExactly) {
  std::vector<CurvePoint> curve;
  // Below 100 kPa a different slope, which must not enter C_c.
  for (const double p : {0.001, 0.003, 0.01, 0.03}) curve.push_back({p, 5.0 - 1.3 * p});
  for (int k = 0; k <= 8; ++k) {
    const double p = 0.1 * std::pow(10.0, k / 4.0);
    curve.push_back({p, 3.1 - 0.7 * std::log10(p)});
  }
  EXPECT_NEAR(compressionIndex(curve), 0.7, 1e-13);

  // 100 kPa a few ulp low (as 1e-3 * 10^(8/4) may be) still counts.
  const double justBelow = std::nextafter(0.1, 0.0);
  EXPECT_NEAR(compressionIndex({{justBelow, 2.0}, {1.0, 1.5}}), 0.5, 1e-12);
  // Increasing e gives a negative index.
  EXPECT_NEAR(compressionIndex({{0.1, 1.0}, {1.0, 1.2}}), -0.2, 1e-12);
  EXPECT_TRUE(std::isnan(compressionIndex({{0.05, 2.0}, {1.0, 1.5}})));
  EXPECT_TRUE(std::isnan(compressionIndex({{0.5, 2.0}, {0.5, 1.5}})));
  EXPECT_TRUE(std::isnan(compressionIndex({})));
}

}  // namespace
}  // namespace claydem::engine
