// The platelet-wall contact law (SPEC 9): penetrating vertices, force K_n max u_k along the
// inward normal at the penetration-weighted centroid; frictionless by default; Coulomb cap.
#include "physics/laws/wall_contact.hpp"

#include <gtest/gtest.h>

#include "geometry/templates.hpp"

namespace claydem::physics {
namespace {

// A body that translated by d over the last step (no turn).
BodyStep slide(const Vec3& d) {
  BodyStep step;
  step.displacement = d;
  return step;
}

std::vector<Vec3> worldVertices(const geometry::Prism& prism, const Pose& pose) {
  std::vector<Vec3> out;
  for (const Vec3& v : prism.vertices()) out.push_back(pose.toWorld(v));
  return out;
}

WallContactParams params(double friction = 0.0) {
  WallContactParams p;
  p.normalStiffness = 3660.0;
  p.shearStiffness = 1830.0;
  p.friction = friction;
  p.gap = 0.9;
  return p;
}

TEST(WallContact, FlatPlateletIsPushedThroughItsFacetCentroid) {
  const geometry::Prism prism = geometry::paperTemplates()[4];
  Pose pose;
  pose.position = Vec3(10.0, -20.0, 20.0 + 0.9 - 0.05);  // 0.05 nm inside the d_m layer
  pose.orientation = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
  WallPlane floor;  // z >= 0
  WallContactHistory history;
  const WallContactForce f =
      evaluateWallContact(worldVertices(prism, pose), floor, params(), BodyStep{}, history);
  ASSERT_TRUE(f.contact);
  EXPECT_NEAR(f.overlap, 0.05, 1e-12);
  EXPECT_NEAR(f.force.z(), 3660.0 * 0.05, 1e-9);
  EXPECT_NEAR(f.force.head<2>().norm(), 0.0, 1e-15);
  // Every bottom vertex is equally deep: the point is the bottom facet's vertex mean, which
  // lies under the centroid only up to the polygon's vertex-vs-area centroid difference; the
  // torque about the centroid has no z component and vanishes for symmetric templates.
  EXPECT_NEAR(f.point.z(), 0.9 - 0.05, 1e-12);
  // The spread is the covariance of the bottom vertices about that point (equal weights),
  // flat along z; the deepest vertex is one of them.
  Mat3 spread = Mat3::Zero();
  int bottom = 0;
  for (const Vec3& x : worldVertices(prism, pose)) {
    if (x.z() > 1.0) continue;
    spread += (x - f.point) * (x - f.point).transpose();
    ++bottom;
  }
  spread /= bottom;
  EXPECT_LT((f.spread - spread).norm(), 1e-9 * spread.norm());
  EXPECT_NEAR(f.spread(2, 2), 0.0, 1e-12);
  EXPECT_NEAR(f.deepest.z(), 0.9 - 0.05, 1e-12);
  const Vec3 torque = (f.point - pose.position).cross(f.force);
  EXPECT_NEAR(torque.z(), 0.0, 1e-9);
  EXPECT_NEAR(f.gap, 0.85, 1e-12);
}

TEST(WallContact, SymmetricTemplateLyingFlatHasNoTorque) {
  const geometry::Prism prism = geometry::paperTemplates()[0];  // the regular octagon
  Pose pose;
  pose.position = Vec3(0.0, 0.0, 20.0 + 0.8);
  WallPlane floor;
  WallContactHistory history;
  const WallContactForce f =
      evaluateWallContact(worldVertices(prism, pose), floor, params(), BodyStep{}, history);
  ASSERT_TRUE(f.contact);
  const Vec3 torque = (f.point - pose.position).cross(f.force);
  EXPECT_LT(torque.norm(), 1e-9 * f.force.norm() * 400.0);
}

TEST(WallContact, TiltedPlateletIsPushedNearItsDeepestCornerWhichRightsIt) {
  const geometry::Prism prism = geometry::paperTemplates()[0];
  Pose pose;
  pose.orientation = Quat(Eigen::AngleAxisd(0.05, Vec3::UnitX()));
  const std::vector<Vec3> body = prism.vertices();
  double lowest = 1e9;
  for (const Vec3& v : body) lowest = std::min(lowest, (pose.orientation * v).z());
  pose.position = Vec3(0.0, 0.0, -lowest + 0.9 - 0.2);  // deepest vertex 0.2 nm inside
  WallPlane floor;
  WallContactHistory history;
  const WallContactForce f =
      evaluateWallContact(worldVertices(prism, pose), floor, params(), BodyStep{}, history);
  ASSERT_TRUE(f.contact);
  EXPECT_NEAR(f.overlap, 0.2, 1e-12);
  EXPECT_NEAR(f.force.z(), 3660.0 * 0.2, 1e-9);
  // The push acts on the low side, so its torque turns the platelet back towards flat:
  // the rotation about x that reduces the tilt is negative.
  const Vec3 torque = (f.point - pose.position).cross(f.force);
  EXPECT_LT(torque.x(), 0.0);
}

TEST(WallContact, NoContactGivesNothingAndForgetsTheHistory) {
  const geometry::Prism prism = geometry::paperTemplates()[0];
  Pose pose;
  pose.position = Vec3(0.0, 0.0, 20.0 + 0.9 + 1e-9);
  WallPlane floor;
  WallContactHistory history;
  history.shearForce = Vec3(1.0, 2.0, 0.0);
  const WallContactForce f =
      evaluateWallContact(worldVertices(prism, pose), floor, params(0.5), BodyStep{}, history);
  EXPECT_FALSE(f.contact);
  EXPECT_EQ(f.force, Vec3::Zero());
  EXPECT_EQ(history.shearForce, Vec3::Zero());
  EXPECT_NEAR(f.gap, 0.9 + 1e-9, 1e-12);
}

TEST(WallContact, FrictionIsElasticThenCappedByCoulomb) {
  const geometry::Prism prism = geometry::paperTemplates()[0];
  Pose pose;
  pose.position = Vec3(0.0, 0.0, 20.0 + 0.9 - 0.1);
  WallPlane floor;
  WallContactHistory history;
  const std::vector<Vec3> w = worldVertices(prism, pose);
  // A small slip loads the shear spring: F_s = -K_s du.
  WallContactForce f =
      evaluateWallContact(w, floor, params(0.5), slide(Vec3(0.01, 0.0, 0.0)), history);
  EXPECT_NEAR(f.force.x(), -1830.0 * 0.01, 1e-9);
  // A large slip hits the cap mu F_n.
  f = evaluateWallContact(w, floor, params(0.5), slide(Vec3(10.0, 0.0, 0.0)), history);
  EXPECT_NEAR(f.force.x(), -0.5 * 3660.0 * 0.1, 1e-9);
  // The normal part of a slip does not load the shear spring.
  WallContactHistory fresh;
  f = evaluateWallContact(w, floor, params(0.5), slide(Vec3(0.0, 0.0, 0.01)), fresh);
  EXPECT_EQ(f.force.head<2>(), Vec2::Zero());
}

}  // namespace
}  // namespace claydem::physics
