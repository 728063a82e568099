// Linear rolling-resistance contact (paper Eq. 13-16; SPEC 8): stiffnesses, the normal
// spring, the incremental shear spring with its Coulomb cap, the rolling spring with its cap
// and the excluded twist, and the carrying of the history into a turned tangent plane.
// Internal units: nm, pN, pN nm, rad, MPa.
#include "physics/laws/rolling_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "physics/units.hpp"

namespace claydem::physics {
namespace {

constexpr double kTol = 1e-12;

void expectVecNear(const Vec3& actual, const Vec3& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

// K_n = 100 pN/nm, xi_k = 2 (K_s = 50 pN/nm), R = 10 nm (K_r = 5000 pN nm/rad),
// mu = 0.5, mu_r = 0.15.
ContactParams simpleParams() {
  return contactParamsFromNormalStiffness(100.0, 2.0, 10.0, 0.5, 0.15);
}

TEST(RollingContact, Eq16StiffnessesFromModulus) {
  // E = 10 MPa (Table 1), R = 183 nm (equal-volume sphere), xi_k = 2.
  const double modulus = 10e6 * units::kPascal;
  ASSERT_DOUBLE_EQ(modulus, 10.0);
  const ContactParams p = contactParamsFromModulus(modulus, 2.0, 183.0, 0.5, 0.15);
  EXPECT_DOUBLE_EQ(p.normalStiffness, 3660.0);                         // 2 E R [pN/nm]
  EXPECT_DOUBLE_EQ(p.normalStiffness / units::kNewtonPerMetre, 3.66);  // N/m
  EXPECT_DOUBLE_EQ(p.shearStiffness, 1830.0);                          // K_n / xi_k
  EXPECT_DOUBLE_EQ(p.rollingStiffness, 1830.0 * 183.0 * 183.0);        // K_s R^2 [pN nm/rad]
  EXPECT_DOUBLE_EQ(p.radius, 183.0);
  EXPECT_DOUBLE_EQ(p.friction, 0.5);
  EXPECT_DOUBLE_EQ(p.rollingFriction, 0.15);
}

TEST(RollingContact, Eq16StiffnessesFromNormalStiffness) {
  // Fig. 9: K_n = 60 N/m = 6e4 pN/nm; xi_k = 1.5, R = 20 nm.
  const ContactParams p =
      contactParamsFromNormalStiffness(60.0 * units::kNewtonPerMetre, 1.5, 20.0, 0.3, 0.1);
  EXPECT_DOUBLE_EQ(p.normalStiffness, 6e4);
  EXPECT_DOUBLE_EQ(p.shearStiffness, 4e4);
  EXPECT_DOUBLE_EQ(p.rollingStiffness, 4e4 * 400.0);
  EXPECT_DOUBLE_EQ(p.friction, 0.3);
  EXPECT_DOUBLE_EQ(p.rollingFriction, 0.1);
}

TEST(RollingContact, EffectiveRadius) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(effectiveRadius(183.0, inf), 183.0);  // wall
  EXPECT_DOUBLE_EQ(effectiveRadius(inf, 30.0), 30.0);
  EXPECT_DOUBLE_EQ(effectiveRadius(100.0, 100.0), 50.0);
  EXPECT_DOUBLE_EQ(effectiveRadius(20.0, 30.0), 12.0);  // 600 / 50
}

TEST(RollingContact, ContactRadiusNames) {
  EXPECT_EQ(std::string(toString(ContactRadius::EqualVolumeSphere)), "equal_volume_sphere");
  EXPECT_EQ(std::string(toString(ContactRadius::HalfThickness)), "half_thickness");
  EXPECT_EQ(std::string(toString(ContactRadius::EqualAreaDisc)), "equal_area_disc");
}

TEST(RollingContact, NormalForceLinearInOverlapAndZeroWhenSeparated) {
  const ContactParams p = simpleParams();
  const Vec3 n = Vec3(1.0, 2.0, 2.0) / 3.0;
  for (double u : {1e-6, 0.1, 0.35, 2.0}) {
    expectVecNear(normalContactForce(p, u, n), 100.0 * u * n, kTol * 100.0 * u);
  }
  EXPECT_EQ(normalContactForce(p, 0.0, n), Vec3::Zero());
  EXPECT_EQ(normalContactForce(p, -0.5, n), Vec3::Zero());

  // The full law: |F_n| = K_n u_n along n_c; F_s and M_r vanish without increments.
  ContactHistory history;
  ContactKinematics k;
  k.overlap = 0.35;
  k.normal = n;
  const ContactForce f = evaluateContact(p, k, history);
  EXPECT_NEAR(f.normalForce, 35.0, kTol);
  expectVecNear(f.force, 35.0 * n, kTol);
  EXPECT_EQ(f.couple, Vec3::Zero());
  EXPECT_FALSE(f.sliding);
  EXPECT_FALSE(f.rolling);
}

TEST(RollingContact, SeparationClearsHistoryAndGivesZero) {
  const ContactParams p = simpleParams();
  for (double overlap : {0.0, -0.2}) {
    ContactHistory history;
    history.shearForce = Vec3(3.0, -1.0, 0.0);
    history.rollingMoment = Vec3(0.0, 7.0, 0.0);
    history.normal = Vec3::UnitZ();
    ContactKinematics k;
    k.overlap = overlap;
    k.shearIncrement = Vec3(0.1, 0.0, 0.0);
    k.rotationIncrement = Vec3(0.0, 0.01, 0.0);
    const ContactForce f = evaluateContact(p, k, history);
    EXPECT_EQ(f.force, Vec3::Zero());
    EXPECT_EQ(f.couple, Vec3::Zero());
    EXPECT_EQ(f.normalForce, 0.0);
    EXPECT_EQ(history.shearForce, Vec3::Zero());
    EXPECT_EQ(history.rollingMoment, Vec3::Zero());
    EXPECT_EQ(history.normal, Vec3::Zero());
  }
}

TEST(RollingContact, ElasticShearBelowCapIsMinusKsSumOfTangentialIncrements) {
  // Fixed normal, random increments with normal components: F_s = -K_s sum du_s.
  const ContactParams p = simpleParams();
  const Vec3 n = Vec3(0.0, 0.6, 0.8);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uni(-0.02, 0.02);
  ContactHistory history;
  ContactKinematics k;
  k.overlap = 1.0;  // F_n = 100 pN, cap 50 pN, never reached below
  k.normal = n;
  Vec3 sum = Vec3::Zero();
  for (int step = 0; step < 40; ++step) {
    k.shearIncrement = Vec3(uni(rng), uni(rng), uni(rng));
    sum += k.shearIncrement - k.shearIncrement.dot(n) * n;
    const ContactForce f = evaluateContact(p, k, history);
    ASSERT_FALSE(f.sliding);
    expectVecNear(history.shearForce, -50.0 * sum, 1e-11);
    expectVecNear(f.force, 100.0 * n - 50.0 * sum, 1e-11);
    EXPECT_NEAR(history.shearForce.dot(n), 0.0, 1e-12);
  }
  EXPECT_LT((50.0 * sum).norm(), 50.0);
  EXPECT_GT((50.0 * sum).norm(), 1.0);  // the test actually loaded the spring
}

TEST(RollingContact, CoulombCapExactAtSliding) {
  const ContactParams p = simpleParams();
  ContactHistory history;
  ContactKinematics k;
  k.overlap = 0.2;  // F_n = 20 pN, cap mu F_n = 10 pN
  k.normal = Vec3::UnitZ();
  k.shearIncrement = Vec3(0.3, -0.4, 0.7);  // trial -K_s du_s = (-15, 20, 0), |.| = 25
  const ContactForce f = evaluateContact(p, k, history);
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(history.shearForce.norm(), 10.0, kTol);
  expectVecNear(history.shearForce, Vec3(-6.0, 8.0, 0.0), kTol);  // scaled back onto the cap
  expectVecNear(f.force, Vec3(-6.0, 8.0, 20.0), kTol);
}

TEST(RollingContact, StickSlipReverseLoadingPath) {
  // du = 0.05 nm along x per step at F_n = 20 pN: each step adds -2.5 pN until the cap of
  // 10 pN; reversing unloads elastically (stick) through zero to +10 pN, then slips again.
  const ContactParams p = simpleParams();
  ContactHistory history;
  ContactKinematics k;
  k.overlap = 0.2;
  k.normal = Vec3::UnitZ();
  struct Step {
    double du;
    double expectedFs;
    bool sliding;
  };
  const std::vector<Step> path = {
      {0.05, -2.5, false},  {0.05, -5.0, false},  {0.05, -7.5, false},  {0.05, -10.0, false},
      {0.05, -10.0, true},  {0.05, -10.0, true},  // slip
      {-0.05, -7.5, false}, {-0.05, -5.0, false}, {-0.05, -2.5, false}, {-0.05, 0.0, false},
      {-0.05, 2.5, false},  {-0.05, 5.0, false},  {-0.05, 7.5, false},  {-0.05, 10.0, false},
      {-0.05, 10.0, true},  {0.05, 7.5, false}};
  for (size_t i = 0; i < path.size(); ++i) {
    k.shearIncrement = Vec3(path[i].du, 0.0, 0.0);
    const ContactForce f = evaluateContact(p, k, history);
    EXPECT_NEAR(history.shearForce.x(), path[i].expectedFs, 1e-12) << "step " << i;
    EXPECT_EQ(history.shearForce.y(), 0.0);
    EXPECT_EQ(history.shearForce.z(), 0.0);
    // Exactly at the cap (step 3, 13) the spring is still elastic.
    EXPECT_EQ(f.sliding, path[i].sliding) << "step " << i;
    EXPECT_LE(history.shearForce.norm(), 10.0 * (1 + 1e-15));
  }
}

TEST(RollingContact, RollingSpringAndCap) {
  // K_r = 5000 pN nm/rad, cap mu_r R F_n = 0.15 * 10 * 20 = 30 pN nm.
  const ContactParams p = simpleParams();
  ContactHistory history;
  ContactKinematics k;
  k.overlap = 0.2;
  k.normal = Vec3::UnitZ();
  k.rotationIncrement = Vec3(0.002, 0.0, 0.0);  // -10 pN nm per step
  const double expected[] = {-10.0, -20.0, -30.0, -30.0, -30.0};
  const bool capped[] = {false, false, false, true, true};
  for (int i = 0; i < 5; ++i) {
    const ContactForce f = evaluateContact(p, k, history);
    EXPECT_NEAR(f.couple.x(), expected[i], 1e-11) << "step " << i;
    EXPECT_EQ(f.rolling, capped[i]) << "step " << i;
    EXPECT_EQ(f.couple, history.rollingMoment);
  }
  // Reverse: elastic unloading from the cap.
  k.rotationIncrement = Vec3(-0.001, 0.0, 0.0);
  const ContactForce f = evaluateContact(p, k, history);
  EXPECT_NEAR(f.couple.x(), -25.0, 1e-11);
  EXPECT_FALSE(f.rolling);
  // A rotation with a general direction is capped onto the cap along the trial moment.
  ContactHistory fresh;
  k.rotationIncrement = Vec3(0.03, 0.04, 0.0);  // trial (-150, -200, 0)
  const ContactForce g = evaluateContact(p, k, fresh);
  EXPECT_TRUE(g.rolling);
  expectVecNear(g.couple, Vec3(-18.0, -24.0, 0.0), 1e-11);
}

TEST(RollingContact, TwistIsExcluded) {
  const ContactParams p = simpleParams();
  const Vec3 n = Vec3(2.0, -1.0, 2.0) / 3.0;
  ContactHistory history;
  ContactKinematics k;
  k.overlap = 0.2;
  k.normal = n;
  k.rotationIncrement = 0.7 * n;  // pure twist: no rolling moment at all
  ContactForce f = evaluateContact(p, k, history);
  EXPECT_LT(f.couple.norm(), 1e-12);
  EXPECT_FALSE(f.rolling);
  // Twist plus bending: only the bending part loads the spring.
  const Vec3 bend = Vec3(1.0, 2.0, 0.0) / std::sqrt(5.0) * 0.001;  // tangent to n
  ASSERT_NEAR(bend.dot(n), 0.0, 1e-15);
  k.rotationIncrement = bend + 0.5 * n;
  f = evaluateContact(p, k, history);
  expectVecNear(f.couple, -5000.0 * bend, 1e-11);
  // The shear increment's normal part is excluded in the same way.
  ContactHistory h2;
  k.rotationIncrement = Vec3::Zero();
  k.shearIncrement = 0.3 * n;
  f = evaluateContact(p, k, h2);
  EXPECT_LT(h2.shearForce.norm(), 1e-12);
  EXPECT_NEAR(f.force.dot(n), 20.0, 1e-12);
}

TEST(RollingContact, HistoryCarriedIntoTurnedTangentPlane) {
  // F_s = (-5, 0, 0) and M_r = (0, -8, 0) stored with n = z; the normal then turns by 10
  // deg about y. The minimal rotation is R_y(10 deg): F_s -> R_y F_s, and M_r (along the
  // rotation axis) is unchanged. Magnitudes are kept and both end up tangent.
  const ContactParams p = simpleParams();
  ContactHistory history;
  ContactKinematics k;
  k.overlap = 1.0;  // caps 50 pN and 150 pN nm: inactive
  k.normal = Vec3::UnitZ();
  k.shearIncrement = Vec3(0.1, 0.0, 0.0);
  k.rotationIncrement = Vec3(0.0, 0.0016, 0.0);
  evaluateContact(p, k, history);
  expectVecNear(history.shearForce, Vec3(-5.0, 0.0, 0.0), kTol);
  expectVecNear(history.rollingMoment, Vec3(0.0, -8.0, 0.0), kTol);

  const double angle = 10.0 * units::kDegree;
  const Mat3 rot = Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
  k.normal = rot * Vec3::UnitZ();
  k.shearIncrement = Vec3::Zero();
  k.rotationIncrement = Vec3::Zero();
  ContactForce f = evaluateContact(p, k, history);
  expectVecNear(history.shearForce, rot * Vec3(-5.0, 0.0, 0.0), kTol);
  expectVecNear(history.rollingMoment, Vec3(0.0, -8.0, 0.0), kTol);
  EXPECT_NEAR(history.shearForce.dot(k.normal), 0.0, kTol);
  EXPECT_EQ(history.normal, k.normal);
  expectVecNear(f.force, 100.0 * k.normal + rot * Vec3(-5.0, 0.0, 0.0), kTol);

  // Rotation and a new increment in one step: F_s = R F_s,old - K_s du_s (du_s in the new
  // tangent plane).
  const Mat3 rot2 = Eigen::AngleAxisd(0.3, Vec3(1.0, 1.0, 0.0).normalized()).toRotationMatrix();
  const Vec3 oldShear = history.shearForce;
  const Vec3 newNormal = rot2 * k.normal;
  k.normal = newNormal;
  k.shearIncrement = Vec3(0.01, 0.02, 0.03);
  const Vec3 du = k.shearIncrement - k.shearIncrement.dot(newNormal) * newNormal;
  evaluateContact(p, k, history);
  // rot2's axis is not along old n x new n in general; the minimal rotation is.
  const Vec3 axis = Vec3(rot * Vec3::UnitZ()).cross(newNormal).normalized();
  const double turn = std::acos(Vec3(rot * Vec3::UnitZ()).dot(newNormal));
  const Mat3 minimal = Eigen::AngleAxisd(turn, axis).toRotationMatrix();
  expectVecNear(history.shearForce, minimal * oldShear - 50.0 * du, 1e-11);
  EXPECT_NEAR(history.shearForce.dot(newNormal), 0.0, kTol);
}

TEST(RollingContact, LargeAndReversedTurnsKeepHistoryTangentAndMagnitude) {
  const ContactParams p = simpleParams();
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 n0 = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    Vec3 n1 = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    if (trial == 0) n1 = -n0;                                    // reversed: projection fallback
    if (trial == 1) n1 = (-n0 + Vec3(1e-9, 0, 0)).normalized();  // nearly reversed
    ContactHistory history;
    const Vec3 t = n0.cross(Vec3(gauss(rng), gauss(rng), gauss(rng))).normalized();
    history.shearForce = 4.0 * t;
    history.rollingMoment = 9.0 * n0.cross(t);
    history.normal = n0;
    ContactKinematics k;
    k.overlap = 1.0;
    k.normal = n1;
    evaluateContact(p, k, history);
    EXPECT_NEAR(history.shearForce.norm(), 4.0, 1e-12) << trial;
    EXPECT_NEAR(history.rollingMoment.norm(), 9.0, 1e-12) << trial;
    EXPECT_NEAR(history.shearForce.dot(n1), 0.0, 1e-12) << trial;
    EXPECT_NEAR(history.rollingMoment.dot(n1), 0.0, 1e-12) << trial;
  }
}

TEST(RollingContact, FirstTouchWithoutStoredNormalProjectsIncrement) {
  // A fresh history (normal zero) with a stored value is projected onto the plane.
  const ContactParams p = simpleParams();
  ContactHistory history;
  history.shearForce = Vec3(3.0, 0.0, 4.0);
  ContactKinematics k;
  k.overlap = 1.0;
  k.normal = Vec3::UnitZ();
  evaluateContact(p, k, history);
  expectVecNear(history.shearForce, Vec3(5.0, 0.0, 0.0), kTol);  // rescaled to |F_s| = 5
}

}  // namespace
}  // namespace claydem::physics
