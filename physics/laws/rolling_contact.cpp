// PFC's linear rolling-resistance contact (paper Eq. 13-16; SPEC 8).
//
// Units: overlap and displacements nm, forces pN, moments pN nm, rotations rad, modulus
// MPa (= pN/nm^2), so K_n = 2 E R is in pN/nm and K_r = K_s R^2 in pN nm/rad.
//
// Carrying the history into the current tangent plane. Between two steps the contact normal
// turns from n_old (stored in the history) to n. The stored shear force and rolling moment
// were tangent to n_old; they are turned by the minimal rotation taking n_old to n (axis
// n_old x n, angle acos(n_old . n)), which keeps their magnitude and makes them tangent to n
// exactly. Rodrigues' formula for that rotation, with k = n_old x n and c = n_old . n:
//   v' = c v + k x v + k (k . v) / (1 + c).
// It is undefined for a reversed normal (c = -1); there (and before the first update, when
// n_old is zero) the vector is instead projected onto the new tangent plane and rescaled to
// its old magnitude. A last projection removes the round-off normal component.
//
// Sign convention: the increments are those of body 1 relative to body 2, and the springs
// resist them, so F_s -= K_s du_s and M_r -= K_r dtheta_r (paper Eq. 14-15 print "+" with
// the opposite sign convention of the increment).
#include "physics/laws/rolling_contact.hpp"

#include <cmath>

namespace claydem::physics {
namespace {

// Below this 1 + n_old . n (normal turned by more than ~179.97 deg in one step) the minimal
// rotation is ill-conditioned and the projection fallback is used.
constexpr double kReversedNormal = 1e-7;

Vec3 tangentialPart(const Vec3& v, const Vec3& normal) { return v - v.dot(normal) * normal; }

// Turns a vector tangent to oldNormal into the tangent plane of newNormal, keeping its length.
Vec3 carryIntoTangentPlane(const Vec3& v, const Vec3& oldNormal, const Vec3& newNormal) {
  if (v.isZero(0.0)) return v;
  const double c = oldNormal.dot(newNormal);
  Vec3 out;
  if (oldNormal.squaredNorm() > 0 && 1.0 + c > kReversedNormal) {
    const Vec3 k = oldNormal.cross(newNormal);
    out = c * v + k.cross(v) + k * (k.dot(v) / (1.0 + c));
  } else {
    out = tangentialPart(v, newNormal);
    const double length = out.norm();
    if (length > 0) out *= v.norm() / length;
  }
  return tangentialPart(out, newNormal);
}

// Scales v back onto |v| <= limit; returns true when the cap was active.
bool capMagnitude(Vec3& v, double limit) {
  const double length = v.norm();
  if (length <= limit) return false;
  if (limit > 0) {
    v *= limit / length;  // length > limit > 0
  } else {
    v.setZero();  // mu = 0 (or mu_r R = 0): no tangential resistance
  }
  return true;
}

}  // namespace

const char* toString(ContactRadius radius) {
  switch (radius) {
    case ContactRadius::EqualVolumeSphere:
      return "equal_volume_sphere";
    case ContactRadius::HalfThickness:
      return "half_thickness";
    case ContactRadius::EqualAreaDisc:
      return "equal_area_disc";
  }
  return "unknown";
}

double effectiveRadius(double radius1, double radius2) {
  // R = R1 R2 / (R1 + R2); a wall (R -> infinity) leaves the other radius.
  if (std::isinf(radius2)) return radius1;
  if (std::isinf(radius1)) return radius2;
  return radius1 * radius2 / (radius1 + radius2);
}

ContactParams contactParamsFromNormalStiffness(double normalStiffness, double stiffnessRatio,
                                               double radius, double friction,
                                               double rollingFriction) {
  // Eq. 16: K_s = K_n / xi_k, K_r = K_s R^2.
  ContactParams params;
  params.normalStiffness = normalStiffness;
  params.shearStiffness = normalStiffness / stiffnessRatio;
  params.rollingStiffness = params.shearStiffness * radius * radius;
  params.friction = friction;
  params.rollingFriction = rollingFriction;
  params.radius = radius;
  return params;
}

ContactParams contactParamsFromModulus(double modulus, double stiffnessRatio, double radius,
                                       double friction, double rollingFriction) {
  // Eq. 16: K_n = 2 E R [MPa nm = pN/nm].
  return contactParamsFromNormalStiffness(2.0 * modulus * radius, stiffnessRatio, radius, friction,
                                          rollingFriction);
}

Vec3 normalContactForce(const ContactParams& params, double overlap, const Vec3& normal) {
  // Eq. 13: F_n = K_n u_n n_c for u_n > 0, else 0.
  if (!(overlap > 0)) return Vec3::Zero();
  return params.normalStiffness * overlap * normal;
}

ContactForce evaluateContact(const ContactParams& params, const ContactKinematics& kinematics,
                             ContactHistory& history) {
  ContactForce out;
  if (!(kinematics.overlap > 0)) {
    history = ContactHistory{};  // the pair has separated: forget F_s and M_r
    return out;
  }
  const Vec3& n = kinematics.normal;
  out.normalForce = params.normalStiffness * kinematics.overlap;  // |F_n| (Eq. 13)

  // Eq. 14: rotate the history, add the elastic increment, apply the Coulomb cap.
  Vec3 shear = carryIntoTangentPlane(history.shearForce, history.normal, n);
  shear -= params.shearStiffness * tangentialPart(kinematics.shearIncrement, n);
  out.sliding = capMagnitude(shear, params.friction * out.normalForce);

  // Eq. 15: the same for the rolling moment; only the bending part of the relative
  // rotation (tangent to n) loads the spring, the twist about n does not (PFC rrlinear).
  Vec3 rolling = carryIntoTangentPlane(history.rollingMoment, history.normal, n);
  rolling -= params.rollingStiffness * tangentialPart(kinematics.rotationIncrement, n);
  out.rolling = capMagnitude(rolling, params.rollingFriction * params.radius * out.normalForce);

  history.shearForce = shear;
  history.rollingMoment = rolling;
  history.normal = n;

  out.force = out.normalForce * n + shear;
  out.couple = rolling;
  return out;
}

}  // namespace claydem::physics
