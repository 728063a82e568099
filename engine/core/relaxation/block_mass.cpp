#include "engine/core/relaxation/block_mass.hpp"

namespace claydem::engine {
namespace {

Mat3 crossMatrix(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// k J J^T with J = (d, r x d): a spring of stiffness k along d acting at the lever r.
void addSpring(Mat6& K, double k, const Vec3& d, const Vec3& r) {
  Vec6 j;
  j.head<3>() = d;
  j.tail<3>() = r.cross(d);
  K.noalias() += k * j * j.transpose();
}

}  // namespace

void addStiffnessPatch(Mat6& K, const physics::StiffnessPatch& p, const Vec3& centroid,
                       const Vec3& load, double side) {
  const Vec3 r = p.point - centroid;
  const Vec3& n = p.direction;
  if (p.normal > 0) {
    addSpring(K, p.normal, n, r);
    // Tipping about the patch point: a point at offset rho moves along n by theta . (rho x n),
    // so a normal stiffness spread over the region resists it with
    // k_n E[(rho x n)(rho x n)^T] = k_n [n]x S [n]x^T; 3 S is the region's half-length
    // squared (uniform along a segment), the largest lever.
    const Mat3 nx = crossMatrix(n);
    K.bottomRightCorner<3, 3>().noalias() += 3.0 * p.normal * nx * p.spread * nx.transpose();
  }
  if (p.shear > 0 || p.rolling > 0 || p.geometric > 0) {
    // Two tangents of n.
    const Vec3 t1 = n.unitOrthogonal();
    const Vec3 t2 = n.cross(t1);
    if (p.geometric > 0) {
      addSpring(K, p.geometric, t1, r);
      addSpring(K, p.geometric, t2, r);
    }
    // A slipping spring the body's load keeps slipping has no tangent stiffness.
    const bool slipping = side * p.slip.dot(load) > 0;
    if (p.shear > 0 && !slipping) {
      const Vec3 rs = p.shearPoint - centroid;
      addSpring(K, p.shear, t1, rs);
      addSpring(K, p.shear, t2, rs);
    }
    if (p.rolling > 0) {
      K.bottomRightCorner<3, 3>().noalias() +=
          p.rolling * (t1 * t1.transpose() + t2 * t2.transpose());
    }
  }
}

physics::StiffnessPatch wallPatch(const physics::WallContactForce& contact, const Vec3& normal,
                                  const physics::WallContactParams& params) {
  physics::StiffnessPatch p;
  p.point = contact.deepest;  // where the overlap is measured (see the pair's patch)
  p.direction = normal;
  p.spread = contact.spread;
  p.normal = params.normalStiffness;
  p.shearPoint = contact.point;  // where the wall's shear spring is loaded
  p.shear = params.friction > 0 ? params.shearStiffness : 0.0;
  const Vec3 shear = contact.force - normal * normal.dot(contact.force);  // on the body
  if (contact.sliding && shear.squaredNorm() > 0) p.slip = -shear.normalized();
  return p;
}

Mat6 trueInertia(double mass, const Mat3& bodyInertia, const Quat& orientation) {
  const Mat3 r = orientation.toRotationMatrix();
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.bottomRightCorner<3, 3>() = r * bodyInertia * r.transpose();
  return m;
}

}  // namespace claydem::engine
