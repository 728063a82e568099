#include "geometry/pair_frame.hpp"

#include <algorithm>
#include <cmath>

namespace claydem::geometry {

namespace {

// A unit vector normal to z, chosen deterministically from the world axis least aligned
// with z (used only when theta = 0, where the result does not depend on the choice).
Vec3 anyNormalTo(const Vec3& z) {
  const Vec3 a = z.cwiseAbs();
  Vec3 axis = Vec3::UnitX();
  if (a.y() <= a.x() && a.y() <= a.z()) axis = Vec3::UnitY();
  if (a.z() < a.x() && a.z() < a.y()) axis = Vec3::UnitZ();
  return (axis - axis.dot(z) * z).normalized();
}

// One facet of a prism (body z = -t/2 or +t/2), placed and projected onto the mid-plane.
// A body vertex v lands at ((R v + c - o) . x, (R v + c - o) . y): two dot products with
// the frame axes taken into the body frame (R^T x, R^T y). The body polygon is
// counter-clockwise seen from body +z, so its projection is counter-clockwise exactly when
// the body z axis points along the mid-plane normal (R e_z . z > 0; |R e_z . z| =
// cos(theta / 2) >= cos 45 deg, never near zero), and is reversed otherwise.
void projectFacet(const Prism& prism, const Pose& pose, bool top, const PairFrame& frame,
                  SmallPolygon& out) {
  const auto& vertices = prism.vertices();
  const int n = prism.edgeCount();
  const Mat3 rotation = pose.orientation.toRotationMatrix();
  const Vec3 bodyX = rotation.transpose() * frame.x;
  const Vec3 bodyY = rotation.transpose() * frame.y;
  const Vec3 offset = pose.position - frame.origin;
  const double x0 = offset.dot(frame.x), y0 = offset.dot(frame.y);
  const bool counterClockwise = rotation.col(2).dot(frame.z) > 0;
  const int first = top ? n : 0;
  out.size = n;
  for (int i = 0; i < n; ++i) {
    const Vec3& v = vertices[first + i];
    out[counterClockwise ? i : n - 1 - i] = Vec2(x0 + bodyX.dot(v), y0 + bodyY.dot(v));
  }
}

}  // namespace

PairFrame computePairFrame(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                           const Pose& pose2) {
  PairFrame f;
  const Vec3 body1 = pose1.toWorldDirection(Vec3::UnitZ()).normalized();
  const Vec3 body2 = pose2.toWorldDirection(Vec3::UnitZ()).normalized();
  Vec3 n1 = body1;
  Vec3 n2 = body2;
  if (n1.dot(n2) < 0) n1 = -n1;
  const Vec3 c1 = pose1.position;
  const Vec3 c2 = pose2.position;
  if ((n1 + n2).dot(c1 - c2) < 0) {
    n1 = -n1;
    n2 = -n2;
  }
  f.n1 = n1;
  f.n2 = n2;
  f.theta = std::acos(std::clamp(n1.dot(n2), -1.0, 1.0));
  f.z = (n1 + n2).normalized();
  const Vec3 axis = n2.cross(n1);
  f.y = axis.norm() > 1e-15 ? Vec3(axis.normalized()) : anyNormalTo(f.z);
  // Make y exactly normal to z (n1 + n2 is normal to n2 x n1 up to round-off).
  f.y = (f.y - f.y.dot(f.z) * f.z).normalized();
  f.x = f.y.cross(f.z);
  f.cosHalf = n1.dot(f.z);

  // Facing facets: platelet 1's on its -z side, platelet 2's on its +z side.
  f.facet1IsTop = body1.dot(f.z) < 0;
  f.facet2IsTop = body2.dot(f.z) > 0;
  f.plane1 = n1.dot(c1) - 0.5 * prism1.thickness();
  f.plane2 = n2.dot(c2) + 0.5 * prism2.thickness();

  // Mid-plane point nearest the centroids' midpoint: (n1 + n2) . r = d1 + d2.
  const Vec3 mid = 0.5 * (c1 + c2);
  const Vec3 sum = n1 + n2;
  const double sumNorm = sum.norm();
  f.origin = mid - ((sum.dot(mid) - (f.plane1 + f.plane2)) / sumNorm) * f.z;

  // Heights of the two facet planes above the mid-plane point origin + x X along z:
  // s1 = (d1 - n1 . p) / (n1 . z), s2 = (d2 - n2 . p) / (n2 . z); h = s1 - s2.
  const double c1z = n1.dot(f.z);
  const double c2z = n2.dot(f.z);
  const double s1 = (f.plane1 - n1.dot(f.origin)) / c1z;
  const double s2 = (f.plane2 - n2.dot(f.origin)) / c2z;
  f.h0 = s1 - s2;
  f.hSlope = -n1.dot(f.x) / c1z + n2.dot(f.x) / c2z;

  projectFacet(prism1, pose1, f.facet1IsTop, f, f.facet1);
  projectFacet(prism2, pose2, f.facet2IsTop, f, f.facet2);
  intersectConvex(f.facet1, f.facet2, f.overlap);
  return f;
}

}  // namespace claydem::geometry
