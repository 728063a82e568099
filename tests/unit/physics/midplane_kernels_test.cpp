// Double layer and small-angle van der Waals over the facets' overlap (SPEC 3-5): analytic
// parallel-plate limits, brute-force quadrature of the defining integrals, band convergence,
// and the theta = 0 / 90 deg limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/pair_sweep.hpp"
#include "geometry/bands.hpp"
#include "geometry/pair_frame.hpp"
#include "physics/laws/double_layer.hpp"
#include "physics/laws/van_der_waals_midplane.hpp"
#include "physics/units.hpp"
#include "support/platelets.hpp"
#include "support/reference_integrals.hpp"

namespace claydem {
namespace {

using geometry::ChordPieces;
using geometry::PairFrame;
using physics::Wrench;

constexpr double kDeg = units::kDegree;

struct Pair {
  geometry::Prism p1, p2;
  Pose pose1, pose2;
  PairFrame frame;
  ChordPieces pieces;
};

Pair makePair(const geometry::Prism& a, const geometry::Prism& b, double theta, double spin,
              Vec2 offsetNm, double gap) {
  Pair p{a, b, {}, {}, {}, {}};
  p.pose1 = engine::platelet1Pose(p.p1, theta, spin, offsetNm, gap);
  p.pose2 = engine::platelet2Pose(p.p2);
  p.frame = geometry::computePairFrame(p.p1, p.pose1, p.p2, p.pose2);
  p.pieces = geometry::chordPieces(p.frame.overlap);
  return p;
}

physics::MediumParams figureMedium() {  // paper 2.1 defaults for Figures 4-8
  physics::MediumParams m = physics::MediumParams::paperTable1(0.0015);
  m.surfacePotential = 0.05;
  return m;
}

// |a - b| <= tol * scale for force and moment about `about`.
void expectWrenchNear(const Wrench& a, const Wrench& b, const Vec3& about, double lengthScale,
                      double tol, const std::string& what) {
  const double f = std::max(a.force.norm(), b.force.norm());
  EXPECT_LE((a.force - b.force).norm(), tol * f)
      << what << " force " << a.force.transpose() << " vs " << b.force.transpose();
  EXPECT_LE((a.momentAbout(about) - b.momentAbout(about)).norm(), tol * f * lengthScale)
      << what << " moment " << a.momentAbout(about).transpose() << " vs "
      << b.momentAbout(about).transpose();
}

double slabSlab(double A, double S, double h, double t1, double t2) {
  return A * S / (6 * std::numbers::pi) *
         (std::pow(h, -3) - std::pow(h + t1, -3) - std::pow(h + t2, -3) +
          std::pow(h + t1 + t2, -3));
}

TEST(MidplaneKernels, ParallelFullOverlapMatchesPlateFormulasForAnyBandCount) {
  const physics::Medium medium(physics::MediumParams::paperTable1(0.16));
  const physics::DoubleLayerLadder dl(medium);
  const auto a = testing::plateletA();
  const physics::VanDerWaalsSlabLadder vdw(medium.params().hamaker, a.thickness());
  const double S = a.polygon().area();
  for (double gap : {0.9, 2.0, 5.0}) {
    for (double shift : {0.0, 0.3}) {
      const Pair p = makePair(a, a, 0.0, 0.0, Vec2::Zero(), gap);
      ASSERT_NEAR(geometry::area(p.frame.overlap), S, 1e-9 * S);
      const double h = gap + shift;
      const double expectedDl =
          2 * medium.params().ionDensity * medium.kT() *
          medium.poissonBoltzmann().excessPressure(0.5 * medium.debyeKappa() * h) * S;
      const double expectedVdw =
          slabSlab(medium.params().hamaker, S, h, a.thickness(), a.thickness());
      const Wrench exactDl = physics::doubleLayerExact(p.frame, p.pieces, dl, shift);
      const Wrench exactVdw =
          physics::vanDerWaalsExact(p.frame, p.pieces, vdw, a.thickness(), shift);
      EXPECT_NEAR(exactDl.force.z(), expectedDl, 1e-9 * expectedDl);
      EXPECT_NEAR(exactVdw.force.z(), -expectedVdw, 1e-9 * expectedVdw);
      for (int n : {1, 8, 4096}) {
        const Wrench bandDl = physics::doubleLayerBands(p.frame, p.pieces, n, dl, shift);
        const Wrench bandVdw =
            physics::vanDerWaalsBands(p.frame, p.pieces, n, vdw, a.thickness(), shift);
        EXPECT_NEAR(bandDl.force.z(), expectedDl, 1e-9 * expectedDl) << n;
        EXPECT_NEAR(bandVdw.force.z(), -expectedVdw, 1e-9 * expectedVdw) << n;
        // Parallel plates: the resultant acts through the overlap's centroid above the axis.
        expectWrenchNear(bandDl, exactDl, p.pose1.position, 500, 1e-9, "dl bands vs exact");
        expectWrenchNear(bandVdw, exactVdw, p.pose1.position, 500, 1e-9, "vdw bands vs exact");
      }
      // Centroid of platelet 1 straight above the overlap's centroid: no torque about it.
      EXPECT_LE(exactDl.momentAbout(p.pose1.position).norm(), 1e-9 * expectedDl * 500);
      EXPECT_LE(exactVdw.momentAbout(p.pose1.position).norm(), 1e-9 * expectedVdw * 500);
    }
  }
}

struct Case {
  int shapes;  // 0: B over C, 1: A over B, 2: C over A
  double thetaDeg, gap, shift;
};

geometry::Prism shape(int which, int pick) {
  const int table[3][2] = {{1, 2}, {0, 1}, {2, 0}};
  switch (table[which][pick]) {
    case 0:
      return testing::plateletA();
    case 1:
      return testing::plateletB();
    default:
      return testing::plateletC();
  }
}

TEST(MidplaneKernels, InclinedExactMatchesBruteForceQuadrature) {
  const Case cases[] = {{0, 0.5, 1.0, 0.0}, {0, 3.0, 0.9, 0.2},  {1, 10.0, 2.0, 0.0},
                        {2, 1.0, 3.0, 0.0}, {1, 30.0, 0.9, 0.5}, {0, 60.0, 1.5, 0.0},
                        {2, 73.0, 1.0, 0.1}};
  for (double concentration : {0.0015, 0.64}) {
    physics::MediumParams mp = figureMedium();
    mp.ionDensity = units::ionDensityFromMolPerLitre(concentration);
    const physics::Medium medium(mp);
    const physics::DoubleLayerLadder dl(medium);
    for (const Case& c : cases) {
      const auto a = shape(c.shapes, 0), b = shape(c.shapes, 1);
      const Pair p = makePair(a, b, c.thetaDeg * kDeg, 17 * kDeg, Vec2(40, -25), c.gap);
      ASSERT_FALSE(p.frame.overlap.empty());
      const physics::VanDerWaalsSlabLadder vdw(mp.hamaker, b.thickness());
      const std::string what =
          "theta " + std::to_string(c.thetaDeg) + " n " + std::to_string(concentration);
      if (c.thetaDeg <= 30) {
        const Wrench exact = physics::doubleLayerExact(p.frame, p.pieces, dl, c.shift);
        const Wrench reference = testing::referenceDoubleLayer(p.frame, dl, c.shift);
        expectWrenchNear(exact, reference, p.pose1.position, 500, 1e-6, "dl " + what);
      }
      const Wrench exact =
          physics::vanDerWaalsExact(p.frame, p.pieces, vdw, a.thickness(), c.shift);
      const Wrench reference =
          testing::referenceVanDerWaals(p.frame, mp.hamaker, a.thickness(), b.thickness(), c.shift);
      expectWrenchNear(exact, reference, p.pose1.position, 500, 1e-6, "vdw " + what);
    }
  }
}

// Band sums of the paper's scheme, recomputed independently band by band.
TEST(MidplaneKernels, BandSumsMatchTheirDefinition) {
  const physics::Medium medium(figureMedium());
  const physics::DoubleLayerLadder dl(medium);
  const auto a = testing::plateletB(), b = testing::plateletC();
  const physics::VanDerWaalsSlabLadder vdw(medium.params().hamaker, b.thickness());
  for (double theta : {2.0, 20.0}) {
    const Pair p = makePair(a, b, theta * kDeg, 17 * kDeg, Vec2(40, -25), 1.0);
    const int n = 8;
    // I's x-extent from its vertices (the clipping is tested in polygon_clip_test).
    double x0 = 1e300, x1 = -1e300;
    for (int i = 0; i < p.frame.overlap.size; ++i) {
      x0 = std::min(x0, p.frame.overlap[i].x());
      x1 = std::max(x1, p.frame.overlap[i].x());
    }
    const double w = (x1 - x0) / n;
    double dlForce = 0, vdwForce = 0;
    const double c = p.frame.cosHalf;
    for (int i = 0; i < n; ++i) {
      const double xa = x0 + i * w, xb = xa + w;
      auto chord = [&](double x) { return testing::overlapChord(p.frame, x).length(); };
      const double area = testing::integrateRelative(chord, xa, xb, 1e-12);
      if (area <= 0) continue;
      const double cx =
          testing::integrateRelative([&](double x) { return x * chord(x); }, xa, xb, 1e-12) / area;
      dlForce += area * dl.pressure(p.frame.gapAt(cx));
      // l_i times the x-integral of Phi over the band, Phi = int f dD / cos(theta/2).
      auto phi = [&](double x) {
        const double d = c * p.frame.gapAt(x);
        return testing::integrateRelative([&](double s) { return vdw.value(0, s); }, d,
                                          d + a.thickness(), 1e-12, 8) /
               c;
      };
      vdwForce += area / w * testing::integrateRelative(phi, xa, xb, 1e-10, 16);
    }
    const Wrench bandDl = physics::doubleLayerBands(p.frame, p.pieces, n, dl, 0.0);
    const Wrench bandVdw = physics::vanDerWaalsBands(p.frame, p.pieces, n, vdw, a.thickness(), 0.0);
    EXPECT_NEAR(bandDl.force.dot(p.frame.z), dlForce, 1e-8 * std::abs(dlForce)) << theta;
    EXPECT_NEAR(-bandVdw.force.dot(p.frame.n2), vdwForce, 1e-8 * vdwForce) << theta;
  }
}

// Error of the band sums against the exact integration shrinks like N^-2 (SPEC 3).
TEST(MidplaneKernels, BandsConvergeToExactLikeInverseSquare) {
  const physics::Medium medium(figureMedium());
  const physics::DoubleLayerLadder dl(medium);
  const auto a = testing::plateletB(), b = testing::plateletC();
  const physics::VanDerWaalsSlabLadder vdw(medium.params().hamaker, b.thickness());
  const Pair p = makePair(a, b, 5 * kDeg, 17 * kDeg, Vec2(40, -25), 1.0);
  const double exactDl = physics::doubleLayerExact(p.frame, p.pieces, dl, 0).force.norm();
  const double exactVdw =
      physics::vanDerWaalsExact(p.frame, p.pieces, vdw, a.thickness(), 0).force.norm();
  double previousDl = 0, previousVdw = 0;
  for (int n : {64, 128, 256, 512, 1024}) {
    const double errDl =
        std::abs(physics::doubleLayerBands(p.frame, p.pieces, n, dl, 0).force.norm() - exactDl);
    const double errVdw = std::abs(
        physics::vanDerWaalsBands(p.frame, p.pieces, n, vdw, a.thickness(), 0).force.norm() -
        exactVdw);
    if (previousDl > 0) {
      EXPECT_NEAR(std::log2(previousDl / errDl), 2.0, 0.35) << "dl at N = " << n;
      EXPECT_NEAR(std::log2(previousVdw / errVdw), 2.0, 0.35) << "vdw at N = " << n;
    }
    previousDl = errDl;
    previousVdw = errVdw;
  }
  EXPECT_LT(previousDl, 1e-4 * exactDl);
  EXPECT_LT(previousVdw, 1e-4 * exactVdw);
}

TEST(MidplaneKernels, ThetaZeroAndNinetyAreFiniteAndContinuous) {
  const physics::Medium medium(figureMedium());
  const physics::DoubleLayerLadder dl(medium);
  const auto a = testing::plateletA(), b = testing::plateletB();
  const physics::VanDerWaalsSlabLadder vdw(medium.params().hamaker, b.thickness());
  for (double base : {0.0, 90.0 * kDeg}) {
    // A tilt of 1e-10 rad moves the far edge by 5e-8 nm: forces change by ~1e-7 relative.
    const double step = base == 0.0 ? 1e-10 : -1e-10;
    const Pair p0 = makePair(a, b, base, 17 * kDeg, Vec2(40, -25), 1.0);
    const Pair p1 = makePair(a, b, base + step, 17 * kDeg, Vec2(40, -25), 1.0);
    for (bool bands : {false, true}) {
      auto dlOf = [&](const Pair& p) {
        return bands ? physics::doubleLayerBands(p.frame, p.pieces, 8, dl, 0)
                     : physics::doubleLayerExact(p.frame, p.pieces, dl, 0);
      };
      auto vdwOf = [&](const Pair& p) {
        return bands ? physics::vanDerWaalsBands(p.frame, p.pieces, 8, vdw, a.thickness(), 0)
                     : physics::vanDerWaalsExact(p.frame, p.pieces, vdw, a.thickness(), 0);
      };
      const Wrench d0 = dlOf(p0), d1 = dlOf(p1), v0 = vdwOf(p0), v1 = vdwOf(p1);
      for (const Wrench* w : {&d0, &d1, &v0, &v1}) {
        ASSERT_TRUE(w->force.allFinite() && w->moment.allFinite());
      }
      ASSERT_GT(v0.force.norm(), 0);
      expectWrenchNear(d0, d1, p0.pose1.position, 500, 1e-6, "dl continuity");
      expectWrenchNear(v0, v1, p0.pose1.position, 500, 1e-6, "vdw continuity");
    }
  }
}

// Parallel facets (h'(x) = 0 exactly) take a shortcut in the exact kernels: the pressure and
// the vdW levels are constant over I and evaluated once. A slope of 1e-200 changes h by
// nothing representable, so the general (quadrature) path must give the same wrench to
// round-off, with and without the SPEC 7 shift.
TEST(MidplaneKernels, ParallelShortcutMatchesTheGeneralPath) {
  const physics::Medium medium(physics::MediumParams::paperTable1(0.16));
  const physics::DoubleLayerLadder dl(medium);
  const auto a = testing::plateletA(), b = testing::plateletB();
  const physics::VanDerWaalsSlabLadder vdw(medium.params().hamaker, b.thickness());
  for (double gap : {0.5, 1.5, 4.0}) {
    for (double spin : {0.0, 17 * kDeg, 61 * kDeg}) {
      const Pair p = makePair(a, b, 0.0, spin, Vec2(40, -25), gap);
      ASSERT_EQ(p.frame.hSlope, 0.0);
      ASSERT_GT(p.pieces.size, 0);
      PairFrame tilted = p.frame;
      tilted.hSlope = 1e-200;
      const double shift = std::max(0.0, 0.9 - gap);
      expectWrenchNear(physics::doubleLayerExact(p.frame, p.pieces, dl, shift),
                       physics::doubleLayerExact(tilted, p.pieces, dl, shift), p.pose1.position,
                       500, 1e-13, "dl shortcut");
      expectWrenchNear(physics::vanDerWaalsExact(p.frame, p.pieces, vdw, a.thickness(), shift),
                       physics::vanDerWaalsExact(tilted, p.pieces, vdw, a.thickness(), shift),
                       p.pose1.position, 500, 1e-13, "vdw shortcut");
    }
  }
}

}  // namespace
}  // namespace claydem
