// Mechanical contact: PFC's linear rolling-resistance model (paper Eq. 13-16; SPEC 8).
//
//   normal   F_n = K_n u_n n_c for u_n > 0, else 0; u_n = d_m - d_n (overlap from the cut-off gap)
//   shear    F_s <- rotate(F_s) - K_s du_s, then |F_s| <= mu |F_n|             (incremental)
//   rolling  M_r <- rotate(M_r) - K_r dtheta_r, then |M_r| <= mu_r R |F_n|    (twist excluded)
//   K_n = 2 E R, K_s = K_n / xi_k, K_r = K_s R^2, R = R1 R2 / (R1 + R2)  (R2 -> inf for a wall)
//
// The law is pure: it writes only its return value and the pair's history record.
// Normal convention (geometry/bullet_hull.hpp): n_c points from body 2 towards body 1;
// all forces and moments returned act on body 1; body 2 receives the opposite force at the
// same point and the opposite couple.
#pragma once

#include "geometry/types.hpp"

namespace claydem::physics {

// Which platelet radius R_k enters K_n = 2 E R (SPEC 8). The paper does not say what PFC
// used for rigid blocks; the default is PFC's sizing of rigid blocks.
enum class ContactRadius { EqualVolumeSphere, HalfThickness, EqualAreaDisc };
const char* toString(ContactRadius radius);

struct ContactParams {
  double normalStiffness = 0;     // K_n [pN/nm]
  double shearStiffness = 0;      // K_s [pN/nm]
  double rollingStiffness = 0;    // K_r [pN nm / rad]
  double friction = 0.5;          // mu, dimensionless (paper Table 1: 0.5)
  double rollingFriction = 0.15;  // mu_r, dimensionless (Table 1: 0.15)
  double radius = 0;              // effective radius R [nm]
};

// Effective radius R1 R2 / (R1 + R2); pass infinity for a wall.
double effectiveRadius(double radius1, double radius2);

// Eq. 16 from the contact modulus E [MPa], the stiffness ratio xi_k and the effective radius.
ContactParams contactParamsFromModulus(double modulus, double stiffnessRatio, double radius,
                                       double friction, double rollingFriction);
// The same with K_n given directly (Fig. 9 uses K_n = 60 N/m); K_s, K_r follow Eq. 16.
ContactParams contactParamsFromNormalStiffness(double normalStiffness, double stiffnessRatio,
                                               double radius, double friction,
                                               double rollingFriction);

// Per-pair history: created when the pair first touches, deleted when it separates
// (the engine owns the lifetime), saved in checkpoints.
struct ContactHistory {
  Vec3 shearForce = Vec3::Zero();     // F_s on body 1 [pN], in the tangent plane of `normal`
  Vec3 rollingMoment = Vec3::Zero();  // M_r on body 1 [pN nm], in the tangent plane
  Vec3 normal = Vec3::Zero();         // n_c at the last update (zero before the first)
};

struct ContactKinematics {
  double overlap = 0;           // u_n = d_m - d_n [nm]; <= 0 means no contact
  Vec3 normal = Vec3::UnitZ();  // n_c, unit, from body 2 towards body 1
  Vec3 shearIncrement =
      Vec3::Zero();  // relative displacement of 1 w.r.t. 2 at the contact point this step [nm]
  Vec3 rotationIncrement = Vec3::Zero();  // relative rotation of 1 w.r.t. 2 this step [rad]
};

struct ContactForce {
  Vec3 force = Vec3::Zero();   // F_n + F_s on body 1 at the contact point [pN]
  Vec3 couple = Vec3::Zero();  // M_r on body 1 [pN nm]
  double normalForce = 0;      // |F_n| [pN]
  bool sliding = false;        // the Coulomb cap was active
  bool rolling = false;        // the rolling cap was active
};

// One step of the full law; updates `history`. With overlap <= 0 returns zero and clears
// the history.
ContactForce evaluateContact(const ContactParams& params, const ContactKinematics& kinematics,
                             ContactHistory& history);

// The normal part alone, K_n u_n n_c (a static snapshot, as in `claydem pair`).
Vec3 normalContactForce(const ContactParams& params, double overlap, const Vec3& normal);

}  // namespace claydem::physics
