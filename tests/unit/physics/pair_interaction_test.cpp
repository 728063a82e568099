// The composed pair interaction (SPEC 3-8, 12): momentum balance for arbitrary placements,
// overlapping ones included; range limits; the mechanical cut-off gap; contact normal rules.
#include "physics/pair_interaction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "engine/pair_sweep.hpp"
#include "geometry/bullet_hull.hpp"
#include "physics/units.hpp"
#include "support/platelets.hpp"

namespace claydem::physics {
namespace {

constexpr double kDeg = units::kDegree;

struct PairSetup {
  geometry::Prism p1 = testing::plateletB();
  geometry::Prism p2 = testing::plateletC();
  geometry::ConvexHull h1{p1};
  geometry::ConvexHull h2{p2};
};

PairForces evaluate(const PairSetup& s, const Pose& pose1, const Pose& pose2, const Medium& medium,
                    const InteractionParams& params) {
  const geometry::ClosestPoints cp = geometry::closestPoints(s.h1, pose1, s.h2, pose2);
  EXPECT_TRUE(cp.valid);
  return evaluatePairStatic({&s.p1, pose1}, {&s.p2, pose2}, cp, medium, params);
}

void expectMomentumBalance(const PairForces& f, const Pose& p1, const Pose& p2) {
  ASSERT_TRUE(f.force1.allFinite() && f.torque1.allFinite() && f.force2.allFinite() &&
              f.torque2.allFinite());
  const double scale = std::max(f.force1.norm(), 1e-30);
  EXPECT_LE((f.force1 + f.force2).norm(), 1e-14 * scale);
  const Vec3 angular =
      f.torque1 + f.torque2 + p1.position.cross(f.force1) + p2.position.cross(f.force2);
  EXPECT_LE(angular.norm(), 1e-9 * scale * (1 + p1.position.norm() + p2.position.norm()));
}

TEST(PairInteraction, MomentumBalancesForRandomPlacementsIncludingOverlaps) {
  const PairSetup s;
  const Medium medium(MediumParams::paperTable1(0.16));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1), gap(-3, 8);
  int overlapping = 0, interacting = 0;
  for (int trial = 0; trial < 300; ++trial) {
    InteractionParams params;
    params.integration = trial % 2 ? Integration::Exact : Integration::Bands;
    const double theta = std::acos(std::abs(unit(rng)));
    const Pose pose1 = engine::platelet1Pose(s.p1, theta, M_PI * unit(rng),
                                             Vec2(200 * unit(rng), 200 * unit(rng)), gap(rng));
    Pose pose2 = engine::platelet2Pose(s.p2);
    pose2.orientation = Quat(Eigen::AngleAxisd(M_PI * unit(rng), Vec3::UnitZ()));
    const PairForces f = evaluate(s, pose1, pose2, medium, params);
    if (f.netDistance < 0) ++overlapping;
    if (f.force1.norm() > 0) ++interacting;
    expectMomentumBalance(f, pose1, pose2);
  }
  EXPECT_GT(overlapping, 20);
  EXPECT_GT(interacting, 200);
}

TEST(PairInteraction, NoColloidalForceBeyondTheCutoff) {
  const PairSetup s;
  const Medium medium(MediumParams::paperTable1(0.0015));
  InteractionParams params;
  const Pose pose2 = engine::platelet2Pose(s.p2);
  const PairForces inside =
      evaluate(s, engine::platelet1Pose(s.p1, 0, 0, Vec2::Zero(), 9.99), pose2, medium, params);
  const PairForces outside =
      evaluate(s, engine::platelet1Pose(s.p1, 0, 0, Vec2::Zero(), 10.01), pose2, medium, params);
  EXPECT_GT(inside.doubleLayer.force.norm(), 0);
  EXPECT_GT(inside.vanDerWaals.force.norm(), 0);
  EXPECT_EQ(outside.force1.norm(), 0);
  EXPECT_EQ(outside.torque1.norm(), 0);
}

TEST(PairInteraction, ColloidalForcesFreezeBelowTheMechanicalGap) {
  const PairSetup s;
  const Medium medium(MediumParams::paperTable1(0.16));
  InteractionParams params;
  const Pose pose2 = engine::platelet2Pose(s.p2);
  const Vec2 offset(-150, 0);  // platelet 1's lowest vertex lies over platelet 2's facet
  for (double theta : {0.0, 4.0 * kDeg}) {
    const PairForces atGap =
        evaluate(s, engine::platelet1Pose(s.p1, theta, 0.2, offset, params.mechanicalGap), pose2,
                 medium, params);
    const PairForces below =
        evaluate(s, engine::platelet1Pose(s.p1, theta, 0.2, offset, 0.4), pose2, medium, params);
    InteractionParams noGap = params;
    noGap.mechanicalGap = 0;
    const PairForces unshifted =
        evaluate(s, engine::platelet1Pose(s.p1, theta, 0.2, offset, 0.4), pose2, medium, noGap);
    EXPECT_LT(atGap.mechanical.force.norm(), 1e-6);  // d_n = d_m up to GJK round-off
    EXPECT_GT(below.mechanical.force.z(), 0);
    // Parallel platelets: every separation is shifted back by exactly d_m - d_n, so the
    // forces are those at d_m. Inclined: the shift is added to h (SPEC 7) while moving the
    // platelet down changes h by cos(theta)/cos(theta/2) times as much, so the forces
    // stay within O(theta^2) of their values at d_m.
    const double tol = theta == 0 ? 1e-12 : 2e-3;
    EXPECT_NEAR((below.doubleLayer.force - atGap.doubleLayer.force).norm(), 0,
                tol * atGap.doubleLayer.force.norm());
    EXPECT_NEAR((below.vanDerWaals.force - atGap.vanDerWaals.force).norm(), 0,
                tol * atGap.vanDerWaals.force.norm());
    // Without the rule the attraction at 0.4 nm would be over twice as large.
    EXPECT_GT(unshifted.vanDerWaals.force.norm(), 2 * atGap.vanDerWaals.force.norm());
  }
}

TEST(PairInteraction, NormalContactFollowsTheCutoffGapAndTheParallelRule) {
  const PairSetup s;
  const Medium medium(MediumParams::paperTable1(0.16));
  InteractionParams params;
  params.normalStiffness = 60.0 * units::kNewtonPerMetre;  // Fig. 9: 60 N/m
  params.mechanicalGap = 1.0;
  const Pose pose2 = engine::platelet2Pose(s.p2);
  // Parallel: along the mid-plane normal, at the centroid of the overlap.
  const Pose flat = engine::platelet1Pose(s.p1, 0, 0.3, Vec2(40, 20), 0.7);
  const PairForces f = evaluate(s, flat, pose2, medium, params);
  EXPECT_NEAR(f.mechanical.force.z(), 60e3 * 0.3, 1e-9 * 60e3 * 0.3);
  EXPECT_NEAR(f.mechanical.force.head<2>().norm(), 0, 1e-12);
  // Inclined beyond the tolerance: GJK's normal (vertex on face: +z). The force acts in the
  // small overlap of the inflated solids at the lowest vertex (0.7 nm above the face, each
  // inflated by 0.5 nm): between z = 0.2 and 0.5 nm, within a few nm of the vertex.
  const Pose tilted = engine::platelet1Pose(s.p1, 5 * kDeg, 0.3, Vec2(-150, 0), 0.7);
  const PairForces g = evaluate(s, tilted, pose2, medium, params);
  EXPECT_NEAR(g.mechanical.force.z(), 60e3 * 0.3, 1e-6 * 60e3 * 0.3);
  Vec3 lowest = Vec3::Constant(INFINITY);
  for (const Vec3& v : s.p1.vertices()) {
    const Vec3 x = tilted.toWorld(v);
    if (x.z() < lowest.z()) lowest = x;
  }
  EXPECT_GT(g.mechanical.reference.z(), 0.2);
  EXPECT_LT(g.mechanical.reference.z(), 0.5);
  EXPECT_LT((g.mechanical.reference - lowest).head<2>().norm(), 10.0);
  // SPEC 8 literally (contact.point: closest_points): midway between the vertex and the face.
  InteractionParams literal = params;
  literal.contactPoint = ContactPoint::ClosestPoints;
  const PairForces h = evaluate(s, tilted, pose2, medium, literal);
  EXPECT_NEAR(h.mechanical.reference.z(), 0.35, 1e-6);
  EXPECT_NEAR((h.mechanical.reference - lowest).head<2>().norm(), 0, 1e-6);
  EXPECT_LT((h.mechanical.force - g.mechanical.force).norm(), 1e-12 * g.mechanical.force.norm());
  // K_n = 2 E R from the modulus with the equal-volume radii (Eq. 16).
  InteractionParams byModulus;
  const ContactParams cp = pairContactParams(byModulus, s.p1, s.p2);
  const double r1 = s.p1.equalVolumeSphereRadius(), r2 = s.p2.equalVolumeSphereRadius();
  EXPECT_NEAR(cp.normalStiffness, 2 * 10.0 * r1 * r2 / (r1 + r2), 1e-12 * cp.normalStiffness);
}

TEST(PairInteraction, LargeAnglesUseTheCuboidAndSkipOptionsApply) {
  const PairSetup s;
  const Medium medium(MediumParams::paperTable1(0.16));
  const Pose pose2 = engine::platelet2Pose(s.p2);
  InteractionParams params;
  const PairForces below = evaluate(s, engine::platelet1Pose(s.p1, 72 * kDeg, 0, Vec2::Zero(), 1.0),
                                    pose2, medium, params);
  const PairForces above = evaluate(s, engine::platelet1Pose(s.p1, 74 * kDeg, 0, Vec2::Zero(), 1.0),
                                    pose2, medium, params);
  EXPECT_FALSE(below.vdwCuboid);
  EXPECT_TRUE(above.vdwCuboid);
  EXPECT_LT(above.vanDerWaals.force.z(), 0);  // attractive: pulls platelet 1 down
  params.skipVdwFrom = 10 * kDeg;
  params.skipVdwTo = 80 * kDeg;
  params.skipDoubleLayerAbove = 10 * kDeg;
  const PairForces skipped = evaluate(
      s, engine::platelet1Pose(s.p1, 45 * kDeg, 0, Vec2::Zero(), 1.0), pose2, medium, params);
  EXPECT_EQ(skipped.vanDerWaals.force.norm(), 0);
  EXPECT_EQ(skipped.doubleLayer.force.norm(), 0);
  const PairForces kept = evaluate(s, engine::platelet1Pose(s.p1, 5 * kDeg, 0, Vec2::Zero(), 1.0),
                                   pose2, medium, params);
  EXPECT_GT(kept.vanDerWaals.force.norm(), 0);
  EXPECT_GT(kept.doubleLayer.force.norm(), 0);
}

// The edge-to-face cuboid is anchored at platelet 1's lowest vertex E (SPEC 6). For an edge
// of its polygon lying parallel to platelet 2's face (theta = 90 deg, the spin that puts an
// edge at the bottom) a turn of 1e-9 rad in the platelet's own plane moves E from one end of
// that edge to the other, and the cuboid is described from its other corner
// (docs/engine.md, "What the measurements showed", 5b). The whole wrench, force and moment
// about each centroid, must not jump with it: the change across the switch is of the order
// of the geometric change (the edge's ends move by 1e-9 rad times their distance from the
// centroid, ~4e-7 nm against a gap of 2 nm).
TEST(PairInteraction, CuboidAnchorJumpLeavesTheWrenchContinuous) {
  const PairSetup s;
  const Medium medium(MediumParams::paperTable1(0.16));
  const Pose pose2 = engine::platelet2Pose(s.p2);
  const double theta = 90 * kDeg;
  // Body x becomes world -z under Ry(90 deg): the lowest vertex is the one of largest x after
  // the spin. The spin at which the two largest are equal puts an edge at the bottom.
  auto topTwo = [&](double spin) {
    std::vector<double> x;
    for (const Vec2& v : s.p1.polygon().vertices())
      x.push_back(std::cos(spin) * v.x() - std::sin(spin) * v.y());
    std::sort(x.begin(), x.end(), std::greater<>());
    return std::pair{x[0], x[1]};
  };
  auto lowestIndex = [&](double spin) {
    int best = 0;
    double bestX = -1e300;
    for (int k = 0; k < s.p1.polygon().size(); ++k) {
      const Vec2& v = s.p1.polygon().vertices()[static_cast<std::size_t>(k)];
      const double x = std::cos(spin) * v.x() - std::sin(spin) * v.y();
      if (x > bestX) {
        bestX = x;
        best = k;
      }
    }
    return best;
  };
  // Bracket a change of the lowest vertex and bisect to the spin where the two tie.
  double lo = 0, hi = 0;
  for (double spin = 0; spin < 2 * M_PI; spin += 0.01) {
    if (lowestIndex(spin) != lowestIndex(spin + 0.01)) {
      lo = spin;
      hi = spin + 0.01;
      break;
    }
  }
  ASSERT_LT(lo, hi);
  const int before = lowestIndex(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (lowestIndex(mid) == before ? lo : hi) = mid;
  }
  const double tie = 0.5 * (lo + hi);
  const auto [first, second] = topTwo(tie);
  ASSERT_NEAR(first, second, 1e-6);
  const double eps = 1e-9;
  ASSERT_NE(lowestIndex(tie - eps), lowestIndex(tie + eps)) << "E jumps across the tie";

  InteractionParams params;
  params.normalStiffness = 6e5;
  const Pose a = engine::platelet1Pose(s.p1, theta, tie - eps, Vec2(30, 20), 2.0);
  const Pose b = engine::platelet1Pose(s.p1, theta, tie + eps, Vec2(30, 20), 2.0);
  const PairForces fa = evaluate(s, a, pose2, medium, params);
  const PairForces fb = evaluate(s, b, pose2, medium, params);
  ASSERT_TRUE(fa.vdwCuboid && fb.vdwCuboid);
  ASSERT_GT(fa.vanDerWaals.force.norm(), 0);
  // The same step of 2e-9 rad on one side of the switch, for the size of the geometric change.
  const Pose c = engine::platelet1Pose(s.p1, theta, tie - 3 * eps, Vec2(30, 20), 2.0);
  const PairForces fc = evaluate(s, c, pose2, medium, params);
  const double scale = fa.force1.norm();
  const double lever = scale * s.p1.boundingRadius();
  // Measured: force 1.6e-13 of itself, torque 6.2e-8 of |F| R_b across the switch.
  EXPECT_LT((fa.force1 - fb.force1).norm(), 3 * (fa.force1 - fc.force1).norm() + 1e-12 * scale);
  EXPECT_LT((fa.torque1 - fb.torque1).norm(), 3 * (fa.torque1 - fc.torque1).norm() + 1e-12 * lever);
  EXPECT_LT((fa.torque2 - fb.torque2).norm(), 3 * (fa.torque2 - fc.torque2).norm() + 1e-12 * lever);
  EXPECT_LT((fa.torque1 - fb.torque1).norm(), 1e-6 * lever);
}

// interaction.dlvo_scale multiplies the double layer and van der Waals exactly (both the small-
// and the large-angle schemes), and with them the step's stiffness estimate; the mechanical
// contact is untouched; 0 leaves only the contact (a mechanical-only bed).
TEST(PairInteraction, DlvoScaleMultipliesTheColloidalPartsAndNothingElse) {
  const PairSetup s;
  const Medium medium(MediumParams::paperTable1(0.16));
  const Pose pose2 = engine::platelet2Pose(s.p2);
  for (const double theta : {3 * kDeg, 80 * kDeg}) {
    for (const double gap : {0.5, 2.0}) {  // in contact, and 1.1 nm beyond d_m
      const Pose pose1 = engine::platelet1Pose(s.p1, theta, 0.3, Vec2(60, -40), gap);
      const geometry::ClosestPoints cp = geometry::closestPoints(s.h1, pose1, s.h2, pose2);
      ASSERT_TRUE(cp.valid);
      auto step = [&](double scale) {
        InteractionParams params;
        params.normalStiffness = 6e5;
        params.dlvoScale = scale;
        ContactHistory history;
        return evaluatePairStep({&s.p1, pose1}, {&s.p2, pose2}, cp, medium, params,
                                pairContactParams(params, s.p1, s.p2), PairMotion{}, history);
      };
      const PairStepForces one = step(1.0), scaled = step(0.25), none = step(0.0);
      const std::string where =
          "theta " + std::to_string(theta / kDeg) + ", gap " + std::to_string(gap);
      ASSERT_GT(one.doubleLayer.force.norm() + one.vanDerWaals.force.norm(), 0) << where;
      for (const auto& [part, partOne] : {std::pair{&scaled.doubleLayer, &one.doubleLayer},
                                          std::pair{&scaled.vanDerWaals, &one.vanDerWaals}}) {
        EXPECT_LE((part->force - 0.25 * partOne->force).norm(), 1e-15 * partOne->force.norm())
            << where;
        EXPECT_LE((part->moment - 0.25 * partOne->moment).norm(),
                  1e-15 * partOne->moment.norm() + 1e-300)
            << where;
      }
      EXPECT_EQ(none.doubleLayer.force.norm() + none.vanDerWaals.force.norm(), 0.0) << where;
      EXPECT_EQ(none.mechanical.force, one.mechanical.force) << where;
      EXPECT_EQ(scaled.mechanical.force, one.mechanical.force) << where;
      expectMomentumBalance(scaled, pose1, pose2);
      if (cp.distance >= 0.9) {  // not in contact: the stiffness is the colloids' alone
        EXPECT_NEAR(scaled.stiffness, 0.25 * one.stiffness, 1e-12 * one.stiffness) << where;
        EXPECT_EQ(none.stiffness, 0.0) << where;
        EXPECT_FALSE(none.interacting) << where;
      } else {
        EXPECT_TRUE(none.contact && none.interacting) << where;
      }
    }
  }
}

}  // namespace
}  // namespace claydem::physics
