// The pieces of the block relaxation (engine/core/relaxation/): the stiffness patch's 6x6
// block (symmetric, positive semi-definite, free modes where nothing resists), the screw step
// (its axis does not move) and the approach limiter (no vertex closes more than allowed,
// motion along the plane kept).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/core/relaxation/approach_limiter.hpp"
#include "engine/core/relaxation/block_mass.hpp"
#include "engine/core/relaxation/motion_common.hpp"
#include "physics/rigid_increment.hpp"

namespace claydem::engine {
namespace {

// A twist (translation, rotation about the centroid c) that turns about the point p.
Vec6 turnAbout(const Vec3& p, const Vec3& c, const Vec3& omega) {
  Vec6 w;
  w.head<3>() = omega.cross(c - p);
  w.tail<3>() = omega;
  return w;
}

TEST(BlockMass, APointContactLeavesTippingAboutItFree) {
  physics::StiffnessPatch patch;
  patch.point = Vec3(100.0, -50.0, -20.0);
  patch.direction = Vec3(0, 0, 1);
  patch.normal = 6e5;
  Mat6 k = Mat6::Zero();
  const Vec3 c = Vec3::Zero();
  addStiffnessPatch(k, patch, c);
  EXPECT_LT((k - k.transpose()).norm(), 1e-9 * k.norm());
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(k);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-9 * k.norm());
  // Rank 1: the push along n at the point. Tipping about any axis through the point, and
  // sliding, cost nothing.
  for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}) {
    const Vec6 w = turnAbout(patch.point, c, axis);
    EXPECT_LT(w.dot(k * w), 1e-9 * k.norm()) << axis.transpose();
  }
  Vec6 push = Vec6::Zero();
  push(2) = 1.0;
  EXPECT_NEAR(push.dot(k * push), 6e5, 1e-6);
}

TEST(BlockMass, ASpreadContactResistsTippingAcrossItsLengthOnly) {
  // An edge 300 nm long along x lying on a face: the spread of a uniform segment.
  physics::StiffnessPatch patch;
  patch.point = Vec3(0, 0, -20.0);
  patch.direction = Vec3(0, 0, 1);
  patch.normal = 6e5;
  patch.spread = Mat3::Zero();
  patch.spread(0, 0) = 300.0 * 300.0 / 12.0;
  Mat6 k = Mat6::Zero();
  addStiffnessPatch(k, patch, Vec3::Zero());
  // Tipping about the edge (x axis through the point) is free; about y it is K_n (L/2)^2.
  const Vec6 aboutEdge = turnAbout(patch.point, Vec3::Zero(), Vec3(1, 0, 0));
  const Vec6 across = turnAbout(patch.point, Vec3::Zero(), Vec3(0, 1, 0));
  EXPECT_LT(aboutEdge.dot(k * aboutEdge), 1e-9 * k.norm());
  EXPECT_NEAR(across.dot(k * across), 6e5 * 150.0 * 150.0, 1e-6 * 6e5 * 150.0 * 150.0);
}

// The shear spring's tangent stiffness is one-sided while it slips (a Coulomb slider): none
// while the body's load drives it on along its slip, K_s once the slip would reverse (the
// spring unloads elastically); a sticking spring always has K_s.
TEST(BlockMass, ASlippingSpringIsFreeOnlyWhileItsLoadKeepsTheSlipGoing) {
  physics::StiffnessPatch patch;
  patch.point = Vec3(0, 0, -20.0);
  patch.shearPoint = patch.point;
  patch.direction = Vec3(0, 0, 1);
  patch.normal = 6e5;
  patch.shear = 3e5;
  Vec6 slide = Vec6::Zero();
  slide(0) = 1.0;
  auto shearStiffness = [&](const Vec3& load, double side) {
    Mat6 k = Mat6::Zero();
    addStiffnessPatch(k, patch, Vec3::Zero(), load, side);
    return slide.dot(k * slide);
  };
  const Vec3 along(2e-4, 0, -4e-4), against(-2e-4, 0, -4e-4);
  EXPECT_NEAR(shearStiffness(along, 1.0), 3e5, 1e-6) << "sticking: K_s whatever the load";
  patch.slip = Vec3(1, 0, 0);  // body 1 slides along +x
  EXPECT_LT(shearStiffness(along, 1.0), 1e-9) << "the load drives body 1 on along its slip";
  EXPECT_NEAR(shearStiffness(against, 1.0), 3e5, 1e-6) << "the slip would reverse";
  // Body 2 slides along -x relative to body 1.
  EXPECT_LT(shearStiffness(against, -1.0), 1e-9);
  EXPECT_NEAR(shearStiffness(along, -1.0), 3e5, 1e-6);
  EXPECT_NEAR(shearStiffness(Vec3::Zero(), 1.0), 3e5, 1e-6) << "no load: the spring counts";
  // The geometric stiffness |F| / d is not friction's: it counts while the spring slips.
  patch.geometric = 1e3;
  EXPECT_NEAR(shearStiffness(along, 1.0), 1e3, 1e-9);
  EXPECT_NEAR(shearStiffness(against, 1.0), 3e5 + 1e3, 1e-6);
}

// The shear spring acts where its increment is measured (the contact's force point), not at
// the deepest vertex where the normal overlap is: a platelet lying flat on a floor with its
// deepest vertex at a corner turns freely about the vertical through the penetration
// centroid (its shear spring does not move), and not about the corner.
TEST(BlockMass, AWallsShearSpringActsAtThePenetrationCentroid) {
  physics::WallContactForce contact;
  contact.contact = true;
  contact.point = Vec3(0, 0, -20.0);        // the penetrating vertices' centroid
  contact.deepest = Vec3(300.0, 0, -20.0);  // one corner a little deeper
  contact.force = Vec3(0, 0, 4e-4);
  physics::WallContactParams params;
  params.normalStiffness = 6e5;
  params.shearStiffness = 3e5;
  params.friction = 0.5;
  const physics::StiffnessPatch patch = wallPatch(contact, Vec3::UnitZ(), params);
  EXPECT_EQ(patch.shearPoint, contact.point);
  EXPECT_EQ(patch.point, contact.deepest);
  Mat6 k = Mat6::Zero();
  addStiffnessPatch(k, patch, Vec3::Zero());
  const Vec6 aboutCentre = turnAbout(contact.point, Vec3::Zero(), Vec3::UnitZ());
  const Vec6 aboutCorner = turnAbout(contact.deepest, Vec3::Zero(), Vec3::UnitZ());
  EXPECT_LT(aboutCentre.dot(k * aboutCentre), 1e-9 * k.norm());
  EXPECT_NEAR(aboutCorner.dot(k * aboutCorner), 3e5 * 300.0 * 300.0,  // K_s r^2
              1e-6 * 3e5 * 300.0 * 300.0);
}

TEST(ScrewStep, TheAxisOfTheTwistStaysPut) {
  // A turn of 2e-3 rad about a pivot 500 nm from the centroid: the first-order step moves the
  // pivot by |theta|^2 r / 2 = 1e-3 nm, the screw step not at all.
  const Vec3 c(0, 0, 0), pivot(400.0, -300.0, -20.0);
  const Vec3 turn = 2e-3 * Vec3(0.3, 1.0, 0.2).normalized();
  const Vec3 step = turn.cross(c - pivot);
  const Vec3 moved = motion::screwDisplacement(step, turn);
  const Vec3 pivotAfter = c + moved + physics::rotationOf(turn) * (pivot - c);
  EXPECT_LT((pivotAfter - pivot).norm(), 1e-12);
  const Vec3 linearAfter = c + step + physics::rotationOf(turn) * (pivot - c);
  EXPECT_GT((linearAfter - pivot).norm(), 1e-4);
  // A pure translation is unchanged.
  EXPECT_EQ(motion::screwDisplacement(Vec3(1, 2, 3), Vec3::Zero()), Vec3(1, 2, 3));
}

TEST(ApproachLimiter, NoVertexClosesMoreThanAllowedAndSlidingIsKept) {
  // A 200 nm square plate 2 nm above a plane (d_m = 0.9), falling at 5 nm per step while
  // sliding along x at 3 nm per step and turning.
  std::vector<Vec3> vertices;
  for (const double x : {-100.0, 100.0})
    for (const double y : {-100.0, 100.0}) vertices.push_back(Vec3(x, y, 2.0));
  const Vec3 c(0, 0, 2.0);
  ApproachPlane plane;
  plane.normal = Vec3(0, 0, 1);
  plane.point = Vec3::Zero();
  plane.share = 1.0;
  plane.landing = 1e-9;
  const double dt = 1.0, gap = 0.9;
  Vec3 v(3.0, 0.0, -5.0), omega(0.0, 1e-3, 0.0);
  limitApproach({plane}, vertices, c, gap, dt, v, omega);
  for (const Vec3& x : vertices) {
    const double approach = -(v + omega.cross(x - c)).z() * dt;
    const double allowed = 0.9 * (x.z() - gap) + plane.landing;
    EXPECT_LE(approach, allowed * (1 + 1e-12) + 0.5 * omega.squaredNorm() * (x - c).norm());
  }
  EXPECT_GT(v.x(), 0.0) << "sliding along the plane goes on";
  // Moving away is not limited.
  Vec3 up(0.0, 0.0, 5.0), none = Vec3::Zero();
  limitApproach({plane}, vertices, c, gap, dt, up, none);
  EXPECT_EQ(up, Vec3(0.0, 0.0, 5.0));
}

}  // namespace
}  // namespace claydem::engine
