// SPEC 7: every kernel returns finite numbers for every geometry, deep overlap included.
// Random convex platelets of very different sizes in arbitrary orientations (not the pair
// sweep's placement), at separations from deep overlap to beyond the cut-off, in both
// integration modes: all outputs finite, momentum balanced.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/bullet_hull.hpp"
#include "geometry/prism_distance.hpp"
#include "physics/pair_interaction.hpp"
#include "physics/units.hpp"

namespace claydem::physics {
namespace {

geometry::Prism randomPrism(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  const int n = 3 + static_cast<int>(unit(rng) * 14);
  const double radius = 50 + 1500 * unit(rng), stretch = 0.3 + 1.4 * unit(rng);
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(2 * M_PI * (i + 0.8 * unit(rng)) / n);
  std::vector<Vec2> vertices;
  for (double a : angles)
    vertices.emplace_back(radius * stretch * std::cos(a), radius * std::sin(a));
  auto polygon = geometry::ConvexPolygon::create(vertices);
  EXPECT_TRUE(polygon) << polygon.error();
  return geometry::Prism::create(polygon.value(), 5 + 95 * unit(rng)).value();
}

Quat randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  return Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
}

TEST(PairRobustness, RandomPlateletsAndPosesGiveFiniteBalancedForces) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(0, 1);
  int overlaps = 0, cuboids = 0, contacts = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const geometry::Prism p1 = randomPrism(rng), p2 = randomPrism(rng);
    const geometry::ConvexHull h1(p1), h2(p2);
    Pose pose1, pose2;
    pose1.orientation = randomRotation(rng);
    pose2.orientation = randomRotation(rng);
    if (trial % 5 == 0) pose1.orientation = pose2.orientation;  // exactly parallel
    // Place platelet 1 along a random direction until the distance hits the target.
    const Vec3 direction = Vec3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized();
    const double target = -20 + 35 * unit(rng);
    double lo = -p1.boundingRadius() - p2.boundingRadius(), hi = -lo + 50;
    for (int it = 0; it < 60; ++it) {
      pose1.position = 0.5 * (lo + hi) * direction;
      const auto cp = geometry::prismClosestPoints(h1, pose1, h2, pose2);
      (cp.valid && cp.distance > target ? hi : lo) = 0.5 * (lo + hi);
    }
    pose1.position = hi * direction;
    const auto cp = geometry::prismClosestPoints(h1, pose1, h2, pose2);
    ASSERT_TRUE(cp.valid) << trial;
    MediumParams mp = MediumParams::paperTable1(trial % 3 == 0 ? 0.001 : 0.64);
    mp.debyeConvention = trial % 2 ? DebyeConvention::Si : DebyeConvention::PaperEq3;
    const Medium medium(mp);
    InteractionParams params;
    params.integration = trial % 2 ? Integration::Exact : Integration::Bands;
    params.bands = 1 + trial % 40;
    const PairForces f = evaluatePairStatic({&p1, pose1}, {&p2, pose2}, cp, medium, params);
    ASSERT_TRUE(f.force1.allFinite() && f.torque1.allFinite() && f.force2.allFinite() &&
                f.torque2.allFinite())
        << trial << " d_n " << cp.distance << " theta " << f.theta;
    const double scale = std::max(f.force1.norm(), 1e-30);
    EXPECT_LE((f.force1 + f.force2).norm(), 1e-14 * scale);
    const Vec3 angular =
        f.torque1 + f.torque2 + pose1.position.cross(f.force1) + pose2.position.cross(f.force2);
    EXPECT_LE(angular.norm(), 1e-9 * scale * (1 + pose1.position.norm()));
    overlaps += cp.distance < 0;
    cuboids += f.vdwCuboid;
    contacts += f.mechanical.force.norm() > 0;
  }
  EXPECT_GT(overlaps, 100);
  EXPECT_GT(cuboids, 20);
  EXPECT_GT(contacts, 150);
}

}  // namespace
}  // namespace claydem::physics
