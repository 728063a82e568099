// interaction.colloid_forces: energy_gradient (docs/physics.md, "Forces from the energy"): the
// colloidal wrench as minus the gradient, over platelet 1's six rigid motions, of the energy of
// the same parts the printed law uses. Checked against what is known exactly:
//   - along the SPEC 7 shift the energy's slope is the printed force (parallel plates, a small
//     platelet tilted over a large one, the edge-to-face cuboid);
//   - sliding two parallel squares changes I by an edge's length per nanometre, so the sliding
//     force is the energy per area times that length (-W(h) dA/dx), which the printed law lacks;
//   - two squares in register sit in a cusp of the energy, which the stencil spreads over
//     +-1e-2 nm;
//   - the field has a potential: no work round closed loops, where the printed law does work;
//   - action and reaction, and the moments that conserve angular momentum.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "geometry/bullet_hull.hpp"
#include "physics/laws/double_layer.hpp"
#include "physics/laws/van_der_waals_slab.hpp"
#include "physics/pair_interaction.hpp"
#include "physics/units.hpp"
#include "support/platelets.hpp"

namespace claydem::physics {
namespace {

constexpr double kThick = 40.0;  // both platelets [nm]

geometry::Prism square(double sideNm) {
  const double s = 0.5 * sideNm / 1000.0;  // makePrism takes um
  return testing::makePrism({{-s, -s}, {s, -s}, {s, s}, {-s, s}}, kThick);
}

struct Pair {
  geometry::Prism p1, p2;
  geometry::ConvexHull h1{p1}, h2{p2};
  Medium medium{MediumParams::paperTable1(0.16)};
  Pose pose2;  // platelet 2's upper facet is z = 0

  Pair(double side1, double side2) : p1(square(side1)), p2(square(side2)) {
    pose2.position = Vec3(0, 0, -0.5 * kThick);
  }

  PairForces forces(const Pose& pose1, ColloidForces mode) const {
    InteractionParams params;
    params.colloidForces = mode;
    const geometry::ClosestPoints cp = geometry::closestPoints(h1, pose1, h2, pose2);
    EXPECT_TRUE(cp.valid);
    return evaluatePairStatic({&p1, pose1}, {&p2, pose2}, cp, medium, params);
  }
  PairForces printed(const Pose& pose1) const { return forces(pose1, ColloidForces::Printed); }
  PairForces gradient(const Pose& pose1) const {
    return forces(pose1, ColloidForces::EnergyGradient);
  }
};

// Platelet 1 turned by `theta` about y (its +x end down), its lowest point `gap` above platelet
// 2's facet plane, its centroid over (dx, dy).
Pose tilted(const geometry::Prism& prism, double theta, double gap, double dx = 0, double dy = 0) {
  Pose p;
  p.orientation = Quat(Eigen::AngleAxisd(theta, Vec3::UnitY()));
  double lowest = 0;
  for (const Vec3& v : prism.vertices()) lowest = std::min(lowest, (p.orientation * v).z());
  p.position = Vec3(dx, dy, gap - lowest);
  return p;
}

// The same with the lowest point at x = xLow instead of the centroid at dx.
Pose tiltedWithLowEndAt(const geometry::Prism& prism, double theta, double gap, double xLow,
                        double dy = 0) {
  Pose p = tilted(prism, theta, gap, 0, dy);
  double lowestZ = 1e300, lowestX = 0;
  for (const Vec3& v : prism.vertices()) {
    const Vec3 r = p.orientation * v;
    if (r.z() < lowestZ - 1e-9 || (std::abs(r.z() - lowestZ) <= 1e-9 && r.x() > lowestX))
      lowestZ = r.z(), lowestX = r.x();
  }
  p.position.x() = xLow - lowestX;
  return p;
}

TEST(PairEnergyGradient, ParallelPlatesGetThePrintedNormalForce) {
  // A small square over a large one, parallel: the energy is A W(h) (double layer) and
  // A e(h) (van der Waals), and its slope in h is the printed force exactly.
  const Pair pair(300, 500);
  for (const double gap : {1.5, 3.0, 6.0}) {
    const Pose pose1 = tilted(pair.p1, 0.0, gap, 40, -30);
    const PairForces a = pair.printed(pose1), b = pair.gradient(pose1);
    const std::string where = "gap " + std::to_string(gap);
    ASSERT_GT(a.doubleLayer.force.z(), 0) << where;
    ASSERT_LT(a.vanDerWaals.force.z(), 0) << where;
    EXPECT_NEAR(b.doubleLayer.force.z(), a.doubleLayer.force.z(), 1e-6 * a.doubleLayer.force.norm())
        << where;
    EXPECT_NEAR(b.vanDerWaals.force.z(), a.vanDerWaals.force.z(), 1e-6 * a.vanDerWaals.force.norm())
        << where;
    // Complete overlap: sliding and turning about the vertical change nothing.
    for (const Wrench* w : {&b.doubleLayer, &b.vanDerWaals}) {
      EXPECT_LE(std::hypot(w->force.x(), w->force.y()), 1e-6 * w->force.norm()) << where;
    }
    // The totals about the centroids agree as well (the moments are of I's centroid).
    EXPECT_LE((b.torque1 - a.torque1).norm(), 1e-5 * a.force1.norm() * 150.0) << where;
  }
}

TEST(PairEnergyGradient, SlidingParallelSquaresGetTheEnergyPerAreaTimesTheEdge) {
  // Two 500 nm squares, platelet 1 slid by dx along x: I is (500 - dx) x 500 nm, so
  // dA/dx = -500 nm and F_x = -dE/dx = 500 nm times the energy per area: W(h) > 0 pushes the
  // squares apart along x (double layer), the van der Waals energy per area -[T_2(h) -
  // T_2(h + t1)] < 0 pulls them back into register. The printed law has no such part.
  const Pair pair(500, 500);
  const DoubleLayerLadder dl(pair.medium);
  const VanDerWaalsSlabLadder vdw(pair.medium.params().hamaker, kThick);
  for (const double gap : {2.0, 4.0}) {
    for (const double dx : {60.0, 200.0}) {
      const Pose pose1 = tilted(pair.p1, 0.0, gap, dx, 0);
      const PairForces a = pair.printed(pose1), b = pair.gradient(pose1);
      const std::string where = "gap " + std::to_string(gap) + ", dx " + std::to_string(dx);
      const double wDl = dl.value(1, gap);
      const double wVdw = -(vdw.value(2, gap) - vdw.value(2, gap + kThick));
      EXPECT_NEAR(b.doubleLayer.force.x(), 500.0 * wDl, 1e-6 * 500.0 * wDl) << where;
      EXPECT_NEAR(b.vanDerWaals.force.x(), 500.0 * wVdw, 1e-6 * 500.0 * std::abs(wVdw)) << where;
      EXPECT_LE(std::abs(a.doubleLayer.force.x()), 1e-12 * a.doubleLayer.force.norm()) << where;
      // The normal parts are the printed ones.
      EXPECT_NEAR(b.doubleLayer.force.z(), a.doubleLayer.force.z(),
                  1e-6 * a.doubleLayer.force.norm())
          << where;
      EXPECT_NEAR(b.vanDerWaals.force.z(), a.vanDerWaals.force.z(),
                  1e-6 * a.vanDerWaals.force.norm())
          << where;
    }
  }
}

TEST(PairEnergyGradient, SquaresInRegisterSitInACusp) {
  // Two equal squares in register: sliding either way by |dx| shrinks I to (500 - |dx|) x
  // 500 nm, so the energy is V-shaped in dx, E = E0 - 500 W_net |dx| (W_net the energy per
  // area, double layer plus van der Waals), and the sliding force jumps from -500 W_net to
  // +500 W_net across the register however small the slide: a minimum of the energy (for
  // W_net < 0, a bond) at which the force does not vanish on either side. Sharp polygons make
  // it (the Derjaguin energy has no edge fringe); equal or edge-aligned platelets bonded face to
  // face, which the energy's in-plane torque turns into register, sit in it (traced in the quick
  // scenario's sediment, docs/engine.md "What the sediment's residual is made of"). The
  // five-point difference spreads the jump over +-2 steps (1e-2 nm) and is exact beyond.
  const Pair pair(500, 500);
  const DoubleLayerLadder dl(pair.medium);
  const VanDerWaalsSlabLadder vdw(pair.medium.params().hamaker, kThick);
  for (const double gap : {2.0, 4.5}) {
    const double wNet = dl.value(1, gap) - (vdw.value(2, gap) - vdw.value(2, gap + kThick));
    for (const double dx : {0.05, 1.0}) {
      const std::string where = "gap " + std::to_string(gap) + ", |dx| " + std::to_string(dx);
      const PairForces right = pair.gradient(tilted(pair.p1, 0.0, gap, dx, 0));
      const PairForces left = pair.gradient(tilted(pair.p1, 0.0, gap, -dx, 0));
      EXPECT_NEAR(right.force1.x(), 500.0 * wNet, 1e-5 * 500.0 * std::abs(wNet)) << where;
      EXPECT_NEAR(left.force1.x(), -500.0 * wNet, 1e-5 * 500.0 * std::abs(wNet)) << where;
    }
    // In register the central difference is the mean of the two slopes: no sliding force.
    const PairForces at = pair.gradient(tilted(pair.p1, 0.0, gap, 0, 0));
    EXPECT_LE(std::abs(at.force1.x()), 1e-6 * 500.0 * std::abs(wNet)) << "gap " << gap;
    // Within the stencil the jump is spread: 2.5e-3 nm off register the five points over
    // +-1e-2 nm give 7/12 of the slope (a spring of ~jump / (4 step)), where the first
    // version's three points over +-1e-4 nm gave all of it (a spring 100 times stiffer).
    const PairForces near = pair.gradient(tilted(pair.p1, 0.0, gap, 2.5e-3, 0));
    EXPECT_NEAR(near.force1.x(), 7.0 / 12.0 * 500.0 * wNet, 1e-3 * 500.0 * std::abs(wNet))
        << "gap " << gap;
  }
}

TEST(PairEnergyGradient, TiltedPlateletGetsThePrintedForceAlongTheShift) {
  // A 300 nm square tilted over a 500 nm one, wholly over it: moving it along z adds the same
  // amount to every h over the same I, so the double layer's z part is the printed one; moving
  // it along n2 adds the same to every distance of platelet 1' from slab 2', so the van der
  // Waals part along n2 is the printed one. Above the switch angle (the cuboid), moving along
  // n2 does the same for the cuboid.
  const Pair pair(300, 500);
  for (const double degrees : {3.0, 20.0, 60.0, 80.0}) {
    const double theta = degrees * units::kDegree;
    const Pose pose1 = tilted(pair.p1, theta, 2.0);
    const PairForces a = pair.printed(pose1), b = pair.gradient(pose1);
    const std::string where = "theta " + std::to_string(degrees);
    ASSERT_GT(a.vanDerWaals.force.norm(), 0) << where;
    const Vec3 n2 = Vec3::UnitZ();
    EXPECT_NEAR(b.vanDerWaals.force.dot(n2), a.vanDerWaals.force.dot(n2),
                1e-6 * a.vanDerWaals.force.norm())
        << where;
    if (degrees < 73.0) {
      ASSERT_GT(a.doubleLayer.force.norm(), 0) << where;
      const Vec3 z = a.doubleLayer.force.normalized();  // the mid-plane normal
      EXPECT_NEAR(b.doubleLayer.force.dot(z), a.doubleLayer.force.norm(),
                  1e-6 * a.doubleLayer.force.norm())
          << where;
      // The wedge: the energy falls towards the wide end (-x here) twice as steeply as the
      // printed law pushes (pair_conservation_test), and in the same sense.
      EXPECT_LT(b.doubleLayer.force.x(), 1.5 * a.doubleLayer.force.x()) << where;
    } else {
      EXPECT_TRUE(a.vdwCuboid) << where;
    }
  }
}

// The work of the field on platelet 1 round a closed loop of its pose, by Simpson's rule on
// each side of a square in the plane of two of the six rigid motions (translations in nm, turns
// in rad scaled by `arm` nm), against the loop integral of |F . dr| (the work's natural scale).
struct LoopWork {
  double work = 0, scale = 0;
};

LoopWork loopWork(const std::function<Vec3(const Pose&, Vec3*)>& field, const Pose& start,
                  int axisA, int axisB, double size, double arm) {
  auto poseAt = [&](double a, double b) {
    Pose p = start;
    Vec3 move = Vec3::Zero(), turn = Vec3::Zero();
    (axisA < 3 ? move[axisA] : turn[axisA - 3]) += axisA < 3 ? a : a / arm;
    (axisB < 3 ? move[axisB] : turn[axisB - 3]) += axisB < 3 ? b : b / arm;
    p.position += move;
    if (turn.norm() > 0)
      p.orientation =
          (Quat(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * p.orientation).normalized();
    return p;
  };
  auto generalised = [&](const Pose& p, int axis) {
    Vec3 torque;
    const Vec3 force = field(p, &torque);
    return axis < 3 ? force[axis] : torque[axis - 3] / arm;
  };
  // Corners (0,0) -> (s,0) -> (s,s) -> (0,s) -> (0,0); each side by Simpson on 16 intervals.
  const double corners[5][2] = {{0, 0}, {size, 0}, {size, size}, {0, size}, {0, 0}};
  LoopWork out;
  constexpr int kIntervals = 16;
  for (int side = 0; side < 4; ++side) {
    const double a0 = corners[side][0], b0 = corners[side][1];
    const double da = corners[side + 1][0] - a0, db = corners[side + 1][1] - b0;
    const int axis = da != 0 ? axisA : axisB;
    const double length = da != 0 ? da : db;
    for (int i = 0; i <= kIntervals; ++i) {
      const double t = double(i) / kIntervals;
      const double weight = (i == 0 || i == kIntervals) ? 1 : (i % 2 ? 4 : 2);
      const double g = generalised(poseAt(a0 + t * da, b0 + t * db), axis);
      out.work += weight * g * length / (3.0 * kIntervals);
      out.scale += weight * std::abs(g * length) / (3.0 * kIntervals);
    }
  }
  return out;
}

TEST(PairEnergyGradient, NoWorkRoundClosedLoopsWhereThePrintedLawDoesWork) {
  // Inclined platelets partly over the edge of another (I a sliver that sliding changes), in
  // the mid-plane scheme and in the cuboid's, 2.5 nm apart. Loops in (x, z), (x, turn about y)
  // and (y, turn about x), 1 nm or 1 nm of arc at the bounding radius: no point comes within
  // d_m, where SPEC 7's shift, set afresh at every pose, would make any field path-dependent.
  const Pair pair(300, 500);
  struct Case {
    double degrees, xLow, dy;
  };
  // The low end 10 nm and 3 nm beyond platelet 2's rim (x = 250 nm), I the sliver inside it;
  // and the cuboid's lowest edge across the rim at y = 250 nm (its footprint about half).
  for (const Case c : {Case{10.0, 260.0, 0.0}, Case{30.0, 253.0, 0.0}, Case{80.0, 100.0, 250.0}}) {
    const Pose start = tiltedWithLowEndAt(pair.p1, c.degrees * units::kDegree, 2.5, c.xLow, c.dy);
    const double arm = pair.p1.boundingRadius();
    for (const ColloidForces mode : {ColloidForces::Printed, ColloidForces::EnergyGradient}) {
      const auto field = [&](const Pose& p, Vec3* torque) {
        const PairForces f = pair.forces(p, mode);
        const Wrench colloid{
            f.doubleLayer.force + f.vanDerWaals.force,
            f.doubleLayer.momentAbout(p.position) + f.vanDerWaals.momentAbout(p.position),
            p.position};
        *torque = colloid.moment;
        return colloid.force;
      };
      double worst = 0;
      for (const auto& axes : {std::pair{0, 2}, std::pair{0, 4}, std::pair{1, 3}}) {
        const LoopWork w = loopWork(field, start, axes.first, axes.second, 1.0, arm);
        ASSERT_GT(w.scale, 0);
        worst = std::max(worst, std::abs(w.work) / w.scale);
      }
      const std::string where = "theta " + std::to_string(c.degrees) + ", " + toString(mode);
      if (mode == ColloidForces::EnergyGradient) {
        EXPECT_LT(worst, 1e-4) << where;
      } else {
        EXPECT_GT(worst, 1e-3) << where;  // the curl of docs/engine.md
      }
    }
  }
}

TEST(PairEnergyGradient, ActionReactionAndAngularMomentum) {
  const Pair pair(300, 500);
  const Pose pose1 = tiltedWithLowEndAt(pair.p1, 25.0 * units::kDegree, 1.5, 253.0, -40.0);
  const PairForces f = pair.gradient(pose1);
  ASSERT_GT(f.force1.norm(), 0);
  EXPECT_EQ(f.force2, Vec3(-f.force1));
  const Vec3 total =
      f.torque1 + f.torque2 + pose1.position.cross(f.force1) + pair.pose2.position.cross(f.force2);
  EXPECT_LE(total.norm(), 1e-12 * f.force1.norm() * pose1.position.norm());
}

}  // namespace
}  // namespace claydem::physics
