// The edge-to-face van der Waals cuboid (paper Eq. 12, Figure 7; SPEC 6): the parallelepiped
// integral of the slab kernel f(h) = (A / 2 pi) [h^-4 - (h + t2)^-4] (Eq. 8) against this
// test's own brute-force 3-D quadrature of the defining integral, edges parallel to the
// plane, the printed closed form, the choice of E, A, F, I, the point-mass limit and the
// moment transport. Internal units: nm, zJ, pN, pN nm.
#include "physics/laws/van_der_waals_cuboid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "geometry/convex_polygon.hpp"
#include "geometry/polygon_clip.hpp"
#include "geometry/prism.hpp"
#include "geometry/templates.hpp"
#include "physics/gauss_legendre.hpp"
#include "physics/laws/separation_floor.hpp"
#include "physics/units.hpp"

namespace claydem::physics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHamaker = 100.0;  // 1e-19 J in zJ
constexpr double kTolerance = 1e-6;

// ---------------------------------------------------------------------------------------
// Brute force: tensor-product Gauss-Legendre on [0, 1]^3, each direction split into
// sub-intervals graded geometrically (ratio 1/2) towards the end where h is lowest, down to
// a first interval over which h changes by a quarter of the box's lowest separation. Along
// any line the integrand's nearest singularity (h = 0) is then at least one sub-interval
// length away, so 10 nodes per sub-interval converge to ~1e-13.

struct Rule1D {
  std::vector<double> nodes, weights;
};

// n-point Gauss-Legendre on [0, 1].
Rule1D gaussLegendre(int n) {
  const GaussLegendreRule general = gaussLegendreRule(n);
  Rule1D rule;
  for (int i = 0; i < n; ++i) {
    rule.nodes.push_back(0.5 * (1 + general.nodes[i]));
    rule.weights.push_back(0.5 * general.weights[i]);
  }
  return rule;
}

// Graded rule along one direction of rate p, with hMin the box's lowest separation.
Rule1D gradedRule(double p, double hMin) {
  static const Rule1D base = gaussLegendre(10);
  std::vector<double> breaks = {0.0, 1.0};
  const double scale = std::abs(p) > 0 ? 0.25 * hMin / std::abs(p) : 1.0;
  if (scale < 0.5) {
    breaks = {0.0};
    std::vector<double> geometric;
    for (double x = 1.0; x > scale; x *= 0.5) geometric.push_back(x);
    geometric.push_back(geometric.back() * 0.5);
    std::reverse(geometric.begin(), geometric.end());
    breaks.insert(breaks.end(), geometric.begin(), geometric.end());
  }
  Rule1D rule;
  for (size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double lo = breaks[s], len = breaks[s + 1] - breaks[s];
    for (size_t q = 0; q < base.nodes.size(); ++q) {
      const double u = lo + len * base.nodes[q];
      rule.nodes.push_back(p < 0 ? 1.0 - u : u);  // grade towards the low end
      rule.weights.push_back(len * base.weights[q]);
    }
  }
  return rule;
}

double kernel(double h, double t2) {
  const double a = 1.0 / (h * h), b = 1.0 / ((h + t2) * (h + t2));
  return kHamaker / (2 * kPi) * (a * a - b * b);
}

// df/dh, for the first-order correction of the point-mass limit.
double kernelSlope(double h, double t2) {
  return -4 * kHamaker / (2 * kPi) * (std::pow(h, -5) - std::pow(h + t2, -5));
}

struct BruteForce {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();  // about `reference`
};

BruteForce bruteForce(const Parallelepiped& box, const SlabPlane& plane, double shift,
                      const Vec3& reference) {
  const Vec3& n = plane.normal;
  const double p1 = n.dot(box.edge1), p2 = n.dot(box.edge2), p3 = n.dot(box.edge3);
  const double hc = plane.distance(box.corner) + shift;
  const double hMin = hc + std::min(p1, 0.0) + std::min(p2, 0.0) + std::min(p3, 0.0);
  const Rule1D ra = gradedRule(p1, hMin), rb = gradedRule(p2, hMin), rc = gradedRule(p3, hMin);
  const double volume = std::abs(box.edge1.dot(box.edge2.cross(box.edge3)));
  double m0 = 0;
  Vec3 first = Vec3::Zero();  // int (r - reference) f
  for (size_t i = 0; i < ra.nodes.size(); ++i) {
    for (size_t j = 0; j < rb.nodes.size(); ++j) {
      double sc = 0, sr = 0;  // int f dc and int c f dc on this line
      const double hab = hc + p1 * ra.nodes[i] + p2 * rb.nodes[j];
      for (size_t k = 0; k < rc.nodes.size(); ++k) {
        const double fw = rc.weights[k] * kernel(hab + p3 * rc.nodes[k], plane.thickness);
        sc += fw;
        sr += fw * rc.nodes[k];
      }
      const double w = ra.weights[i] * rb.weights[j];
      const Vec3 rab = box.corner + ra.nodes[i] * box.edge1 + rb.nodes[j] * box.edge2 - reference;
      m0 += w * sc;
      first += w * (sc * rab + sr * box.edge3);
    }
  }
  BruteForce out;
  out.force = -(volume * m0) * n;
  out.moment = (volume * first).cross(-n);
  return out;
}

double relativeError(const Vec3& actual, const Vec3& expected) {
  return (actual - expected).norm() / expected.norm();
}

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

// The plane (through the origin region, normal n) placed so that the box's lowest vertex
// is at distance `gap`.
SlabPlane planeBelow(const Parallelepiped& box, const Vec3& normal, double gap, double t2) {
  SlabPlane plane;
  plane.normal = normal;
  plane.thickness = t2;
  double lowest = 1e300;
  for (int s = 0; s < 8; ++s) {
    const Vec3 r = box.corner + (s & 1 ? box.edge1 : Vec3::Zero()) +
                   (s & 2 ? box.edge2 : Vec3::Zero()) + (s & 4 ? box.edge3 : Vec3::Zero());
    lowest = std::min(lowest, normal.dot(r));
  }
  plane.offset = lowest - gap;
  return plane;
}

struct Comparison {
  double force = 0, moment = 0;
};

Comparison compare(const Parallelepiped& box, const SlabPlane& plane, double shift) {
  const VanDerWaalsSlabLadder ladder(kHamaker, plane.thickness);
  const Wrench w = parallelepipedAttraction(box, plane, ladder, shift);
  EXPECT_EQ(w.reference, box.corner);
  const BruteForce ref = bruteForce(box, plane, shift, box.corner);
  return {relativeError(w.force, ref.force), relativeError(w.moment, ref.moment)};
}

// ---------------------------------------------------------------------------------------
// (a) Random boxes and orientations against brute force.

TEST(VanDerWaalsCuboid, RandomBoxesMatchBruteForce) {
  std::mt19937 rng(2021);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double gaps[] = {0.5, 1.0, 2.0, 5.0, 10.0};
  double worstForce = 0, worstMoment = 0;
  for (int trial = 0; trial < 15; ++trial) {
    const double t1 = 40 + 20 * uni(rng), edge = 250 + 100 * uni(rng), depth = 300 + 100 * uni(rng);
    const Mat3 rot = randomRotation(rng);
    Parallelepiped box;
    box.corner = Vec3(100 * uni(rng), -50 * uni(rng), 30 * uni(rng));
    box.edge1 = t1 * rot.col(0);
    box.edge2 = edge * rot.col(1);
    box.edge3 = depth * rot.col(2);
    if (trial % 3 == 2) {  // a sheared parallelepiped, not a cuboid
      box.edge2 = edge * (rot.col(1) + 0.3 * rot.col(0)).normalized();
      box.edge3 = depth * (rot.col(2) - 0.2 * rot.col(1)).normalized();
    }
    const double gap = gaps[trial % 5];
    const double t2 = 40 + 20 * uni(rng);
    const SlabPlane plane = planeBelow(box, randomUnit(rng), gap, t2);
    const double shift = trial % 4 == 1 ? 0.7 : 0.0;  // the cut-off shift (SPEC 7)
    const Comparison c = compare(box, plane, shift);
    EXPECT_LT(c.force, kTolerance) << "trial " << trial;
    EXPECT_LT(c.moment, kTolerance) << "trial " << trial;
    worstForce = std::max(worstForce, c.force);
    worstMoment = std::max(worstMoment, c.moment);
  }
  RecordProperty("worst_force_error", std::to_string(worstForce));
  RecordProperty("worst_moment_error", std::to_string(worstMoment));
  std::printf("random boxes: worst relative error force %.2e, moment %.2e\n", worstForce,
              worstMoment);
}

TEST(VanDerWaalsCuboid, ShiftEqualsLoweringThePlane) {
  // f(h + delta) over the box is the same as moving the plane down by delta.
  Parallelepiped box;
  const Mat3 rot = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  box.corner = Vec3(5, 6, 7);
  box.edge1 = 50 * rot.col(0);
  box.edge2 = 300 * rot.col(1);
  box.edge3 = 350 * rot.col(2);
  const SlabPlane plane = planeBelow(box, Vec3(0.1, -0.2, 1).normalized(), 0.6, 50);
  SlabPlane lowered = plane;
  lowered.offset -= 0.3;
  const VanDerWaalsSlabLadder ladder(kHamaker, 50);
  const Wrench shifted = parallelepipedAttraction(box, plane, ladder, 0.3);
  const Wrench moved = parallelepipedAttraction(box, lowered, ladder, 0.0);
  EXPECT_LT(relativeError(shifted.force, moved.force), 1e-12);
  EXPECT_LT(relativeError(shifted.moment, moved.moment), 1e-12);
  // And it is a real change: the attraction at gap 0.9 is well below that at 0.6.
  const Wrench unshifted = parallelepipedAttraction(box, plane, ladder, 0.0);
  EXPECT_LT(shifted.force.norm(), 0.8 * unshifted.force.norm());
}

TEST(VanDerWaalsCuboid, ReparametrisedBoxGivesSameWrench) {
  // The same solid described from its opposite corner (every edge reversed) and with the
  // edges permuted: equal force, equal moment about a common point.
  std::mt19937 rng(99);
  const Mat3 rot = randomRotation(rng);
  Parallelepiped box;
  box.corner = Vec3(1, 2, 3);
  box.edge1 = 45 * rot.col(0);
  box.edge2 = 280 * rot.col(1);
  box.edge3 = 330 * rot.col(2);
  const SlabPlane plane = planeBelow(box, randomUnit(rng), 0.8, 45);
  Parallelepiped flipped;
  flipped.corner = box.corner + box.edge1 + box.edge2 + box.edge3;
  flipped.edge1 = -box.edge3;
  flipped.edge2 = -box.edge1;
  flipped.edge3 = -box.edge2;
  const VanDerWaalsSlabLadder ladder(kHamaker, 45);
  const Wrench a = parallelepipedAttraction(box, plane, ladder, 0.0);
  const Wrench b = parallelepipedAttraction(flipped, plane, ladder, 0.0);
  const Vec3 point(10, 20, 30);
  EXPECT_LT(relativeError(b.force, a.force), 1e-10);
  EXPECT_LT(relativeError(b.momentAbout(point), a.momentAbout(point)), 1e-10);
}

// ---------------------------------------------------------------------------------------
// (b) Edges exactly and nearly parallel to the plane.

// A vertical platelet's cuboid over the plane z = 0: EA (the thickness, 50 nm) tilted by
// eps out of the plane, EF (300 nm) and EI (350 nm) in the x = 0 plane at phi from it.
Parallelepiped tiltedBox(double eps, double phi) {
  Parallelepiped box;
  box.corner = Vec3(0, 0, 1.0);
  box.edge1 = 50.0 * Vec3(std::cos(eps), 0, std::sin(eps));
  box.edge2 = 300.0 * Vec3(0, std::cos(phi), std::sin(phi));
  box.edge3 = 350.0 * Vec3(0, -std::sin(phi), std::cos(phi));
  return box;
}

TEST(VanDerWaalsCuboid, EdgeExactlyParallelMatchesBruteForce) {
  SlabPlane plane;  // z = 0
  plane.thickness = 50;
  // theta = 90 deg exactly: EA has rate exactly 0.
  Parallelepiped box = tiltedBox(0.0, 20 * units::kDegree);
  box.edge1 = Vec3(50, 0, 0);
  ASSERT_EQ(plane.normal.dot(box.edge1), 0.0);
  Comparison c = compare(box, plane, 0.0);
  EXPECT_LT(c.force, kTolerance);
  EXPECT_LT(c.moment, kTolerance);
  const VanDerWaalsSlabLadder ladder(kHamaker, 50);
  const Wrench w = parallelepipedAttraction(box, plane, ladder, 0.0);
  EXPECT_TRUE(w.force.allFinite());
  EXPECT_TRUE(w.moment.allFinite());
  EXPECT_LT(w.force.z(), 0.0);  // attraction towards the slab

  // Two edges parallel (the face EABF lies flat on the plane): rates 0, 0, 350.
  Parallelepiped flat;
  flat.corner = Vec3(0, 0, 2.0);
  flat.edge1 = Vec3(50, 0, 0);
  flat.edge2 = Vec3(0, 300, 0);
  flat.edge3 = Vec3(0, 0, 350);
  c = compare(flat, plane, 0.0);
  EXPECT_LT(c.force, kTolerance);
  EXPECT_LT(c.moment, kTolerance);
  // Analytic: area 50 * 300 times int_2^352 f dh = T_1(2) - T_1(352).
  const Wrench wf = parallelepipedAttraction(flat, plane, ladder, 0.0);
  const double exact = 15000.0 * (ladder.value(1, 2.0) - ladder.value(1, 352.0));
  EXPECT_NEAR(-wf.force.z(), exact, 1e-10 * exact);
  EXPECT_NEAR(wf.force.x(), 0.0, 1e-14 * exact);
}

TEST(VanDerWaalsCuboid, NearlyParallelIsContinuousAndMatchesBruteForce) {
  // Sweep EA's tilt through 0 and through the quadrature/closed-form switch (rate = h0 =
  // 1 nm at eps ~ 0.02): every value equals brute force and the curve is continuous.
  SlabPlane plane;
  plane.thickness = 50;
  const VanDerWaalsSlabLadder ladder(kHamaker, 50);
  const double phi = 25 * units::kDegree;
  const Wrench reference = parallelepipedAttraction(tiltedBox(0.0, phi), plane, ladder, 0.0);
  const double tilts[] = {-1e-9, 1e-12, 1e-9, 1e-6, 1e-4, 0.0199, 0.02, 0.0201, 0.05, 0.2};
  for (double eps : tilts) {
    const Parallelepiped box = tiltedBox(eps, phi);
    const Comparison c = compare(box, plane, 0.0);
    EXPECT_LT(c.force, kTolerance) << "eps " << eps;
    EXPECT_LT(c.moment, kTolerance) << "eps " << eps;
    if (std::abs(eps) <= 1e-6) {
      // Continuity at eps -> 0: EA's far end rises by 50 eps against h ~ 1 nm, so the
      // relative change is below ~4 * 50 eps.
      const Wrench w = parallelepipedAttraction(box, plane, ladder, 0.0);
      const double bound = 200 * std::abs(eps) + 1e-12;
      EXPECT_LT(relativeError(w.force, reference.force), bound) << "eps " << eps;
      EXPECT_LT(relativeError(w.moment, reference.moment), bound) << "eps " << eps;
    }
  }
  // At the branch switch (EA's rate equal to the corner's separation, 1 nm) the two sides
  // agree to far better than the geometric change would allow a jump to hide.
  const double epsSwitch = std::asin(1.0 / 50.0);
  const Wrench below =
      parallelepipedAttraction(tiltedBox(epsSwitch * (1 - 1e-10), phi), plane, ladder, 0);
  const Wrench above =
      parallelepipedAttraction(tiltedBox(epsSwitch * (1 + 1e-10), phi), plane, ladder, 0);
  EXPECT_LT(relativeError(below.force, above.force), 1e-9);
  EXPECT_LT(relativeError(below.moment, above.moment), 1e-9);
}

// ---------------------------------------------------------------------------------------
// (c) The printed closed form, Eq. 12: A (F_a - F_b) / (12 pi n_EA,3 n_EF,3 n_EI,3), with
// F_a - F_b the signed sum over the 8 vertices of 1/h - 1/(h + t2) (sign + at E and at the
// vertices two edges away, - at the vertices one or three edges away). Equivalently, the
// signed sum of H(d) = -[1/d - 1/(d + t2)]/6 times A / (2 pi) over the product of rates.

TEST(VanDerWaalsCuboid, AgreesWithPrintedEq12InGenericOrientation) {
  const Mat3 rot = Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  Parallelepiped box;
  box.corner = Vec3(0, 0, 0);
  const double l1 = 48, l2 = 310, l3 = 340, t2 = 55;
  box.edge1 = l1 * rot.col(0);
  box.edge2 = l2 * rot.col(1);
  box.edge3 = l3 * rot.col(2);
  // Choose the plane normal so that every edge rises away from E (rates > 0, E lowest).
  const Vec3 n = (rot.col(0) * 0.9 + rot.col(1) * 0.3 + rot.col(2) * 0.35).normalized();
  SlabPlane plane;
  plane.normal = n;
  plane.offset = -1.5;  // h_E = 1.5 nm
  plane.thickness = t2;
  const double n1 = n.dot(rot.col(0)), n2 = n.dot(rot.col(1)), n3 = n.dot(rot.col(2));
  ASSERT_GT(n1, 0.1);
  ASSERT_GT(n2, 0.1);
  ASSERT_GT(n3, 0.1);
  double signedSum = 0;  // F_a - F_b
  for (int s = 0; s < 8; ++s) {
    const int ones = (s & 1) + ((s >> 1) & 1) + ((s >> 2) & 1);
    const Vec3 r = box.corner + (s & 1 ? box.edge1 : Vec3::Zero()) +
                   (s & 2 ? box.edge2 : Vec3::Zero()) + (s & 4 ? box.edge3 : Vec3::Zero());
    const double h = plane.distance(r);
    signedSum += (ones % 2 == 0 ? 1.0 : -1.0) * (1.0 / h - 1.0 / (h + t2));
  }
  const double eq12 = kHamaker * signedSum / (12 * kPi * n1 * n2 * n3);
  const VanDerWaalsSlabLadder ladder(kHamaker, t2);
  const Wrench w = parallelepipedAttraction(box, plane, ladder, 0.0);
  EXPECT_NEAR(w.force.dot(-n), eq12, 1e-9 * eq12);
  EXPECT_LT((w.force + eq12 * n).norm(), 1e-9 * eq12);  // along -n2
  // And both against brute force.
  const BruteForce ref = bruteForce(box, plane, 0.0, box.corner);
  EXPECT_NEAR(ref.force.dot(-n), eq12, kTolerance * eq12);
}

// ---------------------------------------------------------------------------------------
// (d) The cuboid EABF-IJKL of a platelet above z = 0 with n1 = (sin theta, 0, cos theta).
//
// The polygon has its vertices on a circle of radius R at 0, 100, 180, 250, 320 deg, so
// vertex 0 has the largest x. Rotating body z onto n1 (about y by theta) maps body x to
// (cos theta, 0, -sin theta): vertex 0 of the bottom facet is lowest (E = 0, A = 5). The
// two lateral faces at vertex 0 have outward normals at -20 deg (edge 4-0) and +50 deg
// (edge 0-1), i.e. world z components -cos 20 sin theta and -cos 50 sin theta: EABF is on
// edge 4-0, F = vertex 4, EI = -L R_y(theta) (cos 20, -sin 20, 0). L is the mean chord,
// 2R (sin 50 + sin 40 + 2 sin 35 + sin 20) / 5.

struct TestPlatelet {
  geometry::Prism prism;
  double radius, thickness;
};

TestPlatelet pentagonPlatelet() {
  const double radius = 450, thickness = 40;
  std::vector<Vec2> v;
  for (double deg : {0.0, 100.0, 180.0, 250.0, 320.0}) {
    v.emplace_back(radius * std::cos(deg * units::kDegree),
                   radius * std::sin(deg * units::kDegree));
  }
  auto polygon = geometry::ConvexPolygon::create(v);
  EXPECT_TRUE(polygon.ok()) << polygon.error();
  auto prism = geometry::Prism::create(polygon.value(), thickness);
  EXPECT_TRUE(prism.ok()) << prism.error();
  // The vertex order is kept (only re-centred): edge vectors equal the input's.
  const auto& pv = prism.value().polygon().vertices();
  for (int i = 0; i < 5; ++i) {
    const Vec2 expected = v[(i + 1) % 5] - v[i];
    EXPECT_NEAR((pv[(i + 1) % 5] - pv[i] - expected).norm(), 0.0, 1e-9);
  }
  return {std::move(prism).value(), radius, thickness};
}

double expectedMeanEdge(double radius) {
  const double d = units::kDegree;
  return 2 * radius *
         (std::sin(50 * d) + std::sin(40 * d) + 2 * std::sin(35 * d) + std::sin(20 * d)) / 5;
}

TEST(VanDerWaalsCuboid, EdgeToFaceCuboidAt80Degrees) {
  const TestPlatelet p = pentagonPlatelet();
  const double theta = 80 * units::kDegree;
  Pose pose;
  pose.orientation = Quat(Eigen::AngleAxisd(theta, Vec3::UnitY()));
  const Vec3 n1 = pose.toWorldDirection(Vec3::UnitZ());
  ASSERT_NEAR((n1 - Vec3(std::sin(theta), 0, std::cos(theta))).norm(), 0, 1e-15);
  // Body vertex 0 of the bottom facet: lift the platelet so that it sits at z = 2 nm.
  const Vec3 bodyE = p.prism.vertices()[0];
  pose.position = Vec3(0, 0, 2.0 - (pose.orientation * bodyE).z());
  SlabPlane plane;
  plane.thickness = 40;

  const Parallelepiped box = edgeToFaceCuboid(p.prism, pose, plane);
  const Vec3 e = pose.toWorld(bodyE);
  EXPECT_NEAR(e.z(), 2.0, 1e-12);
  EXPECT_NEAR((box.corner - e).norm(), 0.0, 1e-12);
  // EA = t1 n1 (bottom to top facet).
  EXPECT_NEAR((box.edge1 - p.thickness * n1).norm(), 0.0, 1e-12);
  // EF: polygon edge 0 -> 4 (at 320 deg), rotated.
  const double d = units::kDegree;
  const Vec3 chord = p.radius * Vec3(std::cos(320 * d) - 1, std::sin(320 * d), 0);
  EXPECT_NEAR((box.edge2 - pose.orientation * chord).norm(), 0.0, 1e-9);
  // EI: into the platelet, by the mean edge length.
  const Vec3 outward = pose.orientation * Vec3(std::cos(20 * d), -std::sin(20 * d), 0);
  const double length = expectedMeanEdge(p.radius);
  EXPECT_NEAR((box.edge3 + length * outward).norm(), 0.0, 1e-9);
  // A genuine cuboid: mutually orthogonal edges, EI rising away from the plane.
  EXPECT_NEAR(box.edge1.dot(box.edge2), 0.0, 1e-9);
  EXPECT_NEAR(box.edge1.dot(box.edge3), 0.0, 1e-9);
  EXPECT_NEAR(box.edge2.dot(box.edge3), 0.0, 1e-9);
  EXPECT_GT(box.edge3.z(), 0.0);

  // End to end: the printed Eq. 12 over this cuboid.
  const VanDerWaalsSlabLadder ladder(kHamaker, 40);
  const Wrench w = vanDerWaalsCuboid(p.prism, pose, plane, ladder, 0.0);
  const Vec3 ua = box.edge1.normalized(), uf = box.edge2.normalized(), ui = box.edge3.normalized();
  double signedSum = 0;
  for (int s = 0; s < 8; ++s) {
    const int ones = (s & 1) + ((s >> 1) & 1) + ((s >> 2) & 1);
    const Vec3 r = box.corner + (s & 1 ? box.edge1 : Vec3::Zero()) +
                   (s & 2 ? box.edge2 : Vec3::Zero()) + (s & 4 ? box.edge3 : Vec3::Zero());
    const double h = r.z();
    signedSum += (ones % 2 == 0 ? 1.0 : -1.0) * (1.0 / h - 1.0 / (h + 40.0));
  }
  const double eq12 = kHamaker * signedSum / (12 * kPi * ua.z() * uf.z() * ui.z());
  EXPECT_NEAR(-w.force.z(), eq12, 1e-8 * std::abs(eq12));
  EXPECT_GT(eq12, 0.0);
}

TEST(VanDerWaalsCuboid, EdgeToFaceCuboidAt90DegreesExactly) {
  // n1 = (1, 0, 0): EA lies in a horizontal line, so E and A are equally low (up to
  // rounding of the rotation); E is either end and everything else follows from it.
  const TestPlatelet p = pentagonPlatelet();
  Pose pose;
  pose.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
  const Vec3 n1 = pose.toWorldDirection(Vec3::UnitZ());
  pose.position = Vec3(0, 0, 1.5 - (pose.orientation * p.prism.vertices()[0]).z());
  SlabPlane plane;
  plane.thickness = 40;
  const Parallelepiped box = edgeToFaceCuboid(p.prism, pose, plane);
  const Vec3 bottom = pose.toWorld(p.prism.vertices()[0]);
  const Vec3 top = pose.toWorld(p.prism.vertices()[5]);
  const bool fromBottom = (box.corner - bottom).norm() < 1e-12;
  EXPECT_TRUE(fromBottom || (box.corner - top).norm() < 1e-12);
  EXPECT_NEAR((box.edge1 - (fromBottom ? 1.0 : -1.0) * p.thickness * n1).norm(), 0.0, 1e-12);
  EXPECT_NEAR(box.edge1.z(), 0.0, 1e-12);  // the parallel edge
  const double d = units::kDegree;
  const Vec3 chord = p.radius * Vec3(std::cos(320 * d) - 1, std::sin(320 * d), 0);
  EXPECT_NEAR((box.edge2 - pose.orientation * chord).norm(), 0.0, 1e-9);
  const Vec3 outward = pose.orientation * Vec3(std::cos(20 * d), -std::sin(20 * d), 0);
  EXPECT_NEAR((box.edge3 + expectedMeanEdge(p.radius) * outward).norm(), 0.0, 1e-9);

  // The attraction is finite, along -z, and equal to brute force.
  const VanDerWaalsSlabLadder ladder(kHamaker, 40);
  const Wrench w = vanDerWaalsCuboid(p.prism, pose, plane, ladder, 0.0);
  const BruteForce ref = bruteForce(box, plane, 0.0, box.corner);
  EXPECT_LT(relativeError(w.force, ref.force), kTolerance);
  EXPECT_LT(relativeError(w.moment, ref.moment), kTolerance);
  EXPECT_LT(w.force.z(), 0.0);
  // Continuity with 89.999 deg (closed-form/quadrature neighbours).
  Pose near = pose;
  near.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2 - 1e-5 * d, Vec3::UnitY()));
  near.position = Vec3(0, 0, 1.5 - (near.orientation * p.prism.vertices()[0]).z());
  const Wrench wn = vanDerWaalsCuboid(p.prism, near, plane, ladder, 0.0);
  EXPECT_LT(relativeError(wn.force, w.force), 1e-4);
}

// ---------------------------------------------------------------------------------------
// (e) Far away: the point-mass limit f(h_centre) V (relative corrections ~ 30 var(h) / h^2).

TEST(VanDerWaalsCuboid, FarBoxIsPointMass) {
  const Mat3 rot = Eigen::AngleAxisd(1.1, Vec3(1, -1, 2).normalized()).toRotationMatrix();
  Parallelepiped box;
  box.edge1 = 50 * rot.col(0);
  box.edge2 = 300 * rot.col(1);
  box.edge3 = 350 * rot.col(2);
  const Vec3 n = Vec3(0.2, 0.1, 1).normalized();
  const double t2 = 45;
  const VanDerWaalsSlabLadder ladder(kHamaker, t2);
  for (double distance : {1e5, 1e6}) {
    box.corner = distance * n;
    SlabPlane plane;
    plane.normal = n;
    plane.thickness = t2;
    const Vec3 centre = box.corner + 0.5 * (box.edge1 + box.edge2 + box.edge3);
    const double volume = 50.0 * 300.0 * 350.0;
    const double pointMass = kernel(plane.distance(centre), t2) * volume;
    const Wrench w = parallelepipedAttraction(box, plane, ladder, 0.0);
    const double tolerance = distance == 1e6 ? 1e-6 : 1e-4;
    EXPECT_LT(relativeError(w.force, -pointMass * n), tolerance) << distance;
    // First moment int (r - corner) f dV to first order in the box size over h:
    // V [f(h_c) (centre - corner) + f'(h_c) Cov(r, h)], Cov(r, h) = sum_i e_i (n . e_i) / 12.
    const Vec3 cov = (box.edge1 * n.dot(box.edge1) + box.edge2 * n.dot(box.edge2) +
                      box.edge3 * n.dot(box.edge3)) /
                     12.0;
    const Vec3 first =
        pointMass * (centre - box.corner) + volume * kernelSlope(plane.distance(centre), t2) * cov;
    EXPECT_LT(relativeError(w.moment, first.cross(-n)), tolerance) << distance;
    if (distance == 1e5) {  // far but not point-like: still equal to brute force
      const BruteForce ref = bruteForce(box, plane, 0.0, box.corner);
      EXPECT_LT(relativeError(w.force, ref.force), kTolerance);
      EXPECT_LT(relativeError(w.moment, ref.moment), kTolerance);
    }
  }
}

// ---------------------------------------------------------------------------------------
// (f) The moment transported by Wrench::momentAbout equals the brute-force moment about
// that point.

TEST(VanDerWaalsCuboid, MomentAboutOtherPointsMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-300.0, 300.0);
  const TestPlatelet p = pentagonPlatelet();
  const double theta = 77 * units::kDegree;
  Pose pose;
  pose.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())) *
                     Quat(Eigen::AngleAxisd(theta, Vec3(0.2, 1, 0).normalized()));
  pose.position = Vec3(10, 20, 500);
  SlabPlane plane;
  plane.thickness = 40;
  // Put the plane 1.2 nm below the lowest vertex.
  double lowest = 1e300;
  for (const Vec3& v : p.prism.vertices()) lowest = std::min(lowest, pose.toWorld(v).z());
  plane.offset = lowest - 1.2;
  const VanDerWaalsSlabLadder ladder(kHamaker, 40);
  const double shift = 0.3;
  const Wrench w = vanDerWaalsCuboid(p.prism, pose, plane, ladder, shift);
  const Parallelepiped box = edgeToFaceCuboid(p.prism, pose, plane);
  for (int trial = 0; trial < 3; ++trial) {
    const Vec3 point =
        trial == 0 ? pose.position : pose.position + Vec3(uni(rng), uni(rng), uni(rng));
    const BruteForce ref = bruteForce(box, plane, shift, point);
    EXPECT_LT(relativeError(w.force, ref.force), kTolerance);
    EXPECT_LT(relativeError(w.momentAbout(point), ref.moment), kTolerance) << trial;
  }
}

// ---------------------------------------------------------------------------------------
// Every geometry gives finite numbers (SPEC 7).

TEST(VanDerWaalsCuboid, BoxThroughThePlaneStaysFinite) {
  // A box reaching below the infinite slab's plane (h < 0 at some vertices) would have an
  // infinite integral; the kernel lifts it so that its lowest point is at kMinSeparation.
  Parallelepiped box = tiltedBox(0.3, 20 * units::kDegree);
  SlabPlane plane;
  plane.thickness = 50;
  ASSERT_EQ(plane.distance(box.corner), 1.0);  // the corner is the lowest point
  ASSERT_GT(plane.normal.dot(box.edge1), 0.0);
  ASSERT_GT(plane.normal.dot(box.edge2), 0.0);
  ASSERT_GT(plane.normal.dot(box.edge3), 0.0);
  const VanDerWaalsSlabLadder ladder(kHamaker, 50);
  const Wrench through = parallelepipedAttraction(box, plane, ladder, -6.0);  // h_min = -5
  const Wrench floor = parallelepipedAttraction(box, plane, ladder, kMinSeparation - 1.0);
  EXPECT_TRUE(through.force.allFinite());
  EXPECT_TRUE(through.moment.allFinite());
  EXPECT_LT(relativeError(through.force, floor.force), 1e-14);
  EXPECT_LT(relativeError(through.moment, floor.moment), 1e-14);
}

// ---------------------------------------------------------------------------------------
// (f) The cuboid's footprint over platelet 2's facet (docs/physics.md, "Cuboid footprint").
// Platelet 2: a 1000 nm square centred at the origin, 40 nm thick, its upper facet z = 0
// (centroid at z = -20). The near face EABF is a horizontal rectangle 40 nm (along x) by
// 300 nm (along y) at z = 1 nm; as it slides across the rim x = 500 the fraction of it
// inside the square is the exact overlap length / 40.

geometry::Prism squarePlatelet(double side, double thickness) {
  const double h = 0.5 * side;
  return geometry::Prism::create(
             geometry::ConvexPolygon::create({{-h, -h}, {h, -h}, {h, h}, {-h, h}}).value(),
             thickness)
      .value();
}

Parallelepiped horizontalFace(double xLow) {
  Parallelepiped box;
  box.corner = Vec3(xLow, -150, 1);
  box.edge1 = Vec3(40, 0, 0);
  box.edge2 = Vec3(0, 300, 0);
  box.edge3 = Vec3(0, 0, 200);  // into platelet 1, away from the plane
  return box;
}

TEST(VanDerWaalsCuboid, FootprintFractionIsTheAreaOverTheFacet) {
  const geometry::Prism square = squarePlatelet(1000, 40);
  Pose pose2;
  pose2.position = Vec3(0, 0, -20);
  for (const double xLow : {-300.0, 460.0}) {  // fully over the facet (up to the rim)
    EXPECT_DOUBLE_EQ(cuboidFootprintFraction(horizontalFace(xLow), square, pose2), 1.0);
  }
  for (const double xLow : {470.0, 490.0, 495.0}) {  // straddling the rim x = 500
    EXPECT_NEAR(cuboidFootprintFraction(horizontalFace(xLow), square, pose2), (500.0 - xLow) / 40.0,
                1e-12);
  }
  for (const double xLow : {500.0, 520.0, -2000.0}) {  // beside the rim, or far away
    EXPECT_EQ(cuboidFootprintFraction(horizontalFace(xLow), square, pose2), 0.0);
  }
  // Platelet 2 turned by 90 deg about z: the same square, the same fractions; moved by
  // (100, 0, 0): the rim moves with it.
  Pose turned = pose2;
  turned.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()));
  EXPECT_NEAR(cuboidFootprintFraction(horizontalFace(480), square, turned), 0.5, 1e-12);
  Pose moved = pose2;
  moved.position.x() += 100;
  EXPECT_NEAR(cuboidFootprintFraction(horizontalFace(580), square, moved), 0.5, 1e-12);
  // The projection is orthogonal to platelet 2's plane: lifting the face or tilting it
  // within the rim's normal plane (edge2 gains a z part) changes nothing.
  Parallelepiped tilted = horizontalFace(480);
  tilted.corner.z() += 7;
  tilted.edge2 = Vec3(0, 300, 60);
  EXPECT_NEAR(cuboidFootprintFraction(tilted, square, pose2), 0.5, 1e-12);
}

TEST(VanDerWaalsCuboid, PlateletBesideTheRimIsNotAttractedByTheMissingPlane) {
  // A platelet standing at 90 deg just beside platelet 2's rim, its lowest edge 5 nm below
  // platelet 2's upper facet (the configuration that kept bonds from resting, docs/engine.md):
  // the solids are 2 nm apart, within the cut-off, and SPEC 6's infinite slab would pull it
  // down hard; only the part over the facet counts, here none. Moved over the facet, the
  // fraction is 1 and the pair gets SPEC 6's cuboid exactly.
  const geometry::Prism square = squarePlatelet(1000, 40);
  const geometry::Prism standing = squarePlatelet(600, 40);
  Pose pose2;
  pose2.position = Vec3(0, 0, -20);
  auto place = [&](double xCentre, double zLowest) {
    Pose p;
    p.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
    p.position = Vec3(xCentre, 0, zLowest + 300);  // body x -> world -z: half side 300 down
    return p;
  };
  SlabPlane plane;
  plane.offset = 0;
  plane.thickness = 40;
  const VanDerWaalsSlabLadder ladder(kHamaker, 40);

  const Pose beside = place(522, -5);  // faces at x = 502 .. 542: 2 nm beside the rim
  const Parallelepiped besideBox = edgeToFaceCuboid(standing, beside, plane);
  EXPECT_EQ(cuboidFootprintFraction(besideBox, square, pose2), 0.0);
  const Wrench infinite = vanDerWaalsCuboid(standing, beside, plane, ladder, 5.9);
  EXPECT_LT(infinite.force.z(), -1.0);  // what the infinite slab alone would give [pN]

  const Pose over = place(300, 1);  // faces at x = 280 .. 320, 1 nm above the facet
  const Parallelepiped overBox = edgeToFaceCuboid(standing, over, plane);
  EXPECT_DOUBLE_EQ(cuboidFootprintFraction(overBox, square, pose2), 1.0);
}

// The fraction skips the clipping when all four corners of the face project inside
// platelet 2's polygon (then it is exactly 1). Over a sweep of faces around and across the
// rim of a paper template, in every orientation, it must equal the clipped area ratio.
TEST(VanDerWaalsCuboid, FootprintShortcutMatchesTheClippedAreaRatio) {
  const auto templates = geometry::paperTemplates();
  const geometry::Prism& prism2 = templates[6];
  Pose pose2;
  pose2.position = Vec3(10, -20, -20);
  pose2.orientation = Quat(Eigen::AngleAxisd(0.4, Vec3(0.1, 0.2, 1.0).normalized()));
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> centre(-600, 600), unit(-1, 1), length(20, 400);
  int inside = 0, straddling = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Parallelepiped box;
    box.corner = pose2.toWorld(Vec3(centre(rng), centre(rng), 20 + 5 * (unit(rng) + 1)));
    box.edge1 = length(rng) * Vec3(unit(rng), unit(rng), 0.3 * unit(rng));
    box.edge2 = length(rng) * Vec3(unit(rng), unit(rng), 0.3 * unit(rng));
    box.edge3 = Vec3(0, 0, 1);
    // Reference: the projected face clipped by the facet polygon, in platelet 2's frame.
    geometry::SmallPolygon face, facet, clipped;
    for (const Vec3& corner :
         {box.corner, Vec3(box.corner + box.edge1), Vec3(box.corner + box.edge1 + box.edge2),
          Vec3(box.corner + box.edge2)}) {
      const Vec3 b = pose2.orientation.conjugate() * (corner - pose2.position);
      face.push(Vec2(b.x(), b.y()));
    }
    geometry::makeCounterClockwise(face);
    const double faceArea = geometry::area(face);
    if (!(faceArea > 1e-6 * box.edge1.norm() * box.edge2.norm())) continue;
    for (const Vec2& v : prism2.polygon().vertices()) facet.push(v);
    geometry::intersectConvex(face, facet, clipped);
    const double expected = clipped.empty() ? 0.0 : geometry::area(clipped) / faceArea;
    const double fraction = cuboidFootprintFraction(box, prism2, pose2);
    EXPECT_NEAR(fraction, expected, 1e-12) << "trial " << trial;
    if (fraction == 1.0) ++inside;
    if (fraction > 0 && fraction < 1) ++straddling;
  }
  EXPECT_GT(inside, 50);  // the sweep exercises the shortcut and the clip
  EXPECT_GT(straddling, 50);
}

// The edge-to-face cuboids of a paper template from the switch angle to 90 deg: a shallow
// edge is integrated with 2, 4 or 8 Gauss-Legendre nodes depending on how much it changes
// the separation (r = p / h0 at each corner); every choice must match brute force.
TEST(VanDerWaalsCuboid, EdgeToFaceCuboidsOfATemplateMatchBruteForce) {
  const auto templates = geometry::paperTemplates();
  const geometry::Prism& prism1 = templates[3];
  SlabPlane plane;
  plane.thickness = 40;
  double worst = 0;
  for (double thetaDeg : {74.0, 80.0, 86.0, 89.9, 90.0}) {
    for (double spin : {0.0, 0.3, 1.1}) {
      for (double gap : {0.5, 2.0, 8.0}) {
        Pose pose;
        pose.orientation = Quat(Eigen::AngleAxisd(thetaDeg * units::kDegree, Vec3::UnitY())) *
                           Quat(Eigen::AngleAxisd(spin, Vec3::UnitZ()));
        double lowest = 1e300;
        for (const Vec3& v : prism1.vertices())
          lowest = std::min(lowest, (pose.orientation * v).z());
        pose.position = Vec3(0, 0, gap - lowest);
        const Parallelepiped box = edgeToFaceCuboid(prism1, pose, plane);
        const Comparison c = compare(box, plane, gap < 0.9 ? 0.9 - gap : 0.0);
        EXPECT_LT(c.force, 1e-9) << thetaDeg << " deg, spin " << spin << ", gap " << gap;
        EXPECT_LT(c.moment, 1e-9) << thetaDeg << " deg, spin " << spin << ", gap " << gap;
        worst = std::max({worst, c.force, c.moment});
      }
    }
  }
  std::printf("template cuboids: worst relative error %.2e\n", worst);
}

}  // namespace
}  // namespace claydem::physics
