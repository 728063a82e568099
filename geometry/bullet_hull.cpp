// Bullet adapter: one btConvexHullShape per platelet template and GJK/EPA closest points.
//
// Margin choice: the hull is built with a collision margin of exactly 0 nm. Bullet's GJK
// works on the margin-free core (localGetSupportVertexWithoutMargin) and then subtracts
// marginA + marginB from the core distance; with zero margins the reported distance is
// the exact distance between the prisms themselves, with nothing to add back. The
// default margin (CONVEX_DISTANCE_MARGIN = 0.04 in the length unit) would silently shift
// every distance by 0.08 nm, which is 16% of the smallest gap of interest (0.5 nm). The
// price of zero margins is that touching or overlapping prisms always go to the EPA
// penetration solver (a margin would let GJK handle shallow overlap); overlap is the rare
// case here, since the mechanical cut-off gap keeps surfaces ~1 nm apart.
//
// Frames: the hull vertices are the prism's body-frame vertices (centroid at the origin,
// extrusion along body z). Bullet receives each body's pose as a btTransform, shifted so
// that body 2's centroid is at the origin (coordinates stay ~1e3 nm even in a 1e5 nm box),
// and returns points that are shifted back to the world frame; lengths stay in nm
// throughout (physics/units.hpp).
//
// Checks: every result is tested before it is returned. For a separation d > 0 along the
// unit normal n (from 2 to 1), the slab separation
//   s(n) = min_{x in 1} n.x - max_{x in 2} n.x
// is a lower bound on the true distance and equals d only if n is the true normal; for a
// penetration, -s(n) is the overlap along n, which EPA's depth must reproduce. Both points
// must also lie on the surfaces of their solids. Bullet's GJK fails these checks in rare
// degenerate configurations (seen: exactly parallel facets under a rotation, where it
// returned the right distance with a wrong normal; a tilted vertex, where it returned a
// point 18 nm off the solid). A failed query is repeated with the bodies swapped, and if
// that fails too the result is valid = false, never silently wrong.
#include "geometry/bullet_hull.hpp"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace claydem::geometry {

struct ConvexHull::Impl {
  btConvexHullShape shape;
};

namespace {

// Consistency tolerance of a Bullet result against the support functions [nm]. Exact
// results agree to ~1e-13 nm (coordinates ~1e3 nm, double rounding); 1e-7 nm leaves room
// for EPA's own convergence tolerance while still catching any wrong feature.
constexpr double kCheckTolerance = 1e-7;

btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 toEigen(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btTransform toBt(const Pose& pose) {
  const Quat q = pose.orientation.normalized();
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBt(pose.position));
}

// min and max of n.x over the placed prism (its vertices), n a world direction.
void supportRange(const Prism& prism, const Pose& pose, const Vec3& n, double& lo, double& hi) {
  const Vec3 nBody = pose.orientation.conjugate() * n;  // n in the body frame
  const double offset = n.dot(pose.position);
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Vec3& v : prism.vertices()) {
    const double s = nBody.dot(v);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  lo += offset;
  hi += offset;
}

// Largest signed distance of world point x from the prism's face planes: 0 on the
// boundary, < 0 inside, > 0 outside (where it bounds the true distance from below).
double faceExcess(const Prism& prism, const Pose& pose, const Vec3& x) {
  const Vec3 y = pose.orientation.conjugate() * (x - pose.position);
  double excess = std::abs(y.z()) - prism.halfThickness();
  const auto& v = prism.polygon().vertices();
  const int n = prism.edgeCount();
  for (int i = 0; i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];  // counter-clockwise: outward normal (e_y, -e_x)
    const double outward = (e.y() * (y.x() - v[i].x()) - e.x() * (y.y() - v[i].y())) / e.norm();
    excess = std::max(excess, outward);
  }
  return excess;
}

bool allFinite(const ClosestPoints& r) {
  return std::isfinite(r.distance) && r.pointOn1.allFinite() && r.pointOn2.allFinite() &&
         r.normal.allFinite();
}

// One Bullet query with body 2's centroid moved to the origin (offsets are added back),
// then the checks of the file comment. valid = false if Bullet reports nothing or a check
// fails.
ClosestPoints bulletQuery(const ConvexHull& hull1, const Pose& pose1, const ConvexHull& hull2,
                          const Pose& pose2) {
  // Fresh solver state per call: Bullet's detectors cache their separating axis and
  // simplex as instance state, so sharing them between threads is a data race (STYLE 3).
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&hull1.impl().shape, &hull2.impl().shape, &simplex, &epa);

  const Vec3 origin = pose2.position;
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = toBt(Pose{pose1.position - origin, pose1.orientation});
  input.m_transformB = toBt(Pose{Vec3::Zero(), pose2.orientation});
  input.m_maximumDistanceSquared = BT_LARGE_FLOAT;  // always report, however far apart

  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);

  ClosestPoints result;
  if (!out.m_hasResult) return result;  // valid = false

  // Bullet reports the normal on B (= body 2) pointing towards A (= body 1), the point on
  // B, and the signed distance; the point on A is the point on B moved by the distance
  // along the normal (this holds for penetration too, where the distance is negative).
  result.distance = out.m_distance;
  result.normal = toEigen(out.m_normalOnBInWorld);
  result.pointOn2 = toEigen(out.m_pointInWorld) + origin;
  const double len = result.normal.norm();
  if (!(len > 0.5 && len < 2.0)) return ClosestPoints{};
  result.normal /= len;
  result.pointOn1 = result.pointOn2 + result.distance * result.normal;
  if (!allFinite(result)) return ClosestPoints{};

  // The distance must equal the slab separation along the normal ...
  double lo1 = 0, hi1 = 0, lo2 = 0, hi2 = 0;
  supportRange(hull1.prism(), pose1, result.normal, lo1, hi1);
  supportRange(hull2.prism(), pose2, result.normal, lo2, hi2);
  const double slab = lo1 - hi2;  // separation along the normal (< 0: overlap)
  if (!(std::abs(slab - result.distance) <= kCheckTolerance)) return ClosestPoints{};
  // ... and both points must lie on the surfaces of their solids.
  if (!(std::abs(faceExcess(hull1.prism(), pose1, result.pointOn1)) <= kCheckTolerance)) {
    return ClosestPoints{};
  }
  if (!(std::abs(faceExcess(hull2.prism(), pose2, result.pointOn2)) <= kCheckTolerance)) {
    return ClosestPoints{};
  }
  result.valid = true;
  return result;
}

}  // namespace

ConvexHull::ConvexHull(const Prism& prism) : prism_(&prism), impl_(std::make_unique<Impl>()) {
  for (const Vec3& v : prism.vertices()) impl_->shape.addPoint(toBt(v), false);
  impl_->shape.recalcLocalAabb();
  impl_->shape.setMargin(0.0);  // exact core distances, see the file comment
}

ConvexHull::~ConvexHull() = default;
ConvexHull::ConvexHull(ConvexHull&&) noexcept = default;
ConvexHull& ConvexHull::operator=(ConvexHull&&) noexcept = default;

ClosestPoints closestPoints(const ConvexHull& hull1, const Pose& pose1, const ConvexHull& hull2,
                            const Pose& pose2) {
  const auto finite = [](const Pose& p) {
    return p.position.allFinite() && p.orientation.coeffs().allFinite() &&
           p.orientation.squaredNorm() > 0;
  };
  if (!finite(pose1) || !finite(pose2)) return ClosestPoints{};  // valid = false
  ClosestPoints r = bulletQuery(hull1, pose1, hull2, pose2);
  if (r.valid) return r;
  // Bullet's GJK occasionally stalls on a degenerate simplex (exactly parallel facets,
  // congruent edges) and returns a wrong normal or a closest point off the solid. The
  // query with the bodies swapped takes a different path through the simplex; if it passes
  // the checks, its answer (normal flipped, points swapped) is used.
  const ClosestPoints swapped = bulletQuery(hull2, pose2, hull1, pose1);
  if (!swapped.valid) return ClosestPoints{};
  r = swapped;
  r.normal = -swapped.normal;
  r.pointOn1 = swapped.pointOn2;
  r.pointOn2 = swapped.pointOn1;
  return r;
}

}  // namespace claydem::geometry
