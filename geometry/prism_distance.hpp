// Exact separation distance between two placed platelets (SPEC 7, the net distance d_n),
// specialised for right prisms and faster than Bullet's general GJK (SPEC 14).
//
// Method: GJK on the Minkowski difference of the two prisms, written for their support
// functions. The support of a prism in a body-frame direction d is the support vertex of
// its polygon for (d_x, d_y) plus (sign d_z) t/2 along the extrusion axis, so a support
// query is one scan over the polygon's vertices. Every result is certified: GJK keeps an
// upper bound (the distance between two points that lie on the solids) and a lower bound
// (the separation of the two support planes along the current direction), and a
// separation is reported only when the two agree to kPrismDistanceAccuracy.
//
// Same record and convention as geometry/bullet_hull.hpp: the unit normal points from
// body 2 towards body 1, the distance is signed (< 0 penetration), points are world frame.
#pragma once

#include <array>
#include <cstdint>

#include "geometry/bullet_hull.hpp"
#include "geometry/prism.hpp"
#include "geometry/types.hpp"

namespace claydem::geometry {

// Largest certified gap (upper - lower bound) accepted for a separation [nm]. The lower
// bound is the support plane along the computed direction v/|v|, whose rounding error
// (~eps |x| / d for coordinates |x| ~ 1e3 nm and gap d) tilts the plane across the
// platelet: the bound then lags by ~eps |x|^2 / d, up to ~1e-9 nm at d = 0.5 nm, while the
// distance itself (second order in the tilt) agrees with exact references to ~1e-12 nm.
inline constexpr double kPrismDistanceAccuracy = 1e-7;

// Below this separation [nm] the prisms are treated as touching or overlapping and the
// answer comes from the separating axes (prismSeparatingAxis) instead.
inline constexpr double kPrismTouchDistance = 1e-9;

enum class PrismGjkStatus {
  kSeparated,     // points.valid, certified distance > kPrismTouchDistance
  kTouching,      // distance below kPrismTouchDistance, or overlap: ask the separating axes
  kNotConverged,  // bounds did not meet (never observed in tests), or non-finite input
};

struct PrismGjkResult {
  ClosestPoints points;  // valid only for kSeparated
  PrismGjkStatus status = PrismGjkStatus::kNotConverged;
  int iterations = 0;     // support queries made
  double lowerBound = 0;  // certified: lowerBound <= true distance <= points.distance [nm]
};

// Warm start for the next query of the same pair, kept in the pair history (STYLE 3): the
// vertex ids (Prism::vertices() order) of the final simplex, i.e. the closest features.
// Between DEM steps they rarely change, and a query seeded with them usually ends after
// one support query. A cache that does not fit the prisms (ids out of range) is ignored;
// a stale one costs iterations, never accuracy.
struct PrismGjkCache {
  int count = 0;  // 0: empty
  std::array<std::int16_t, 4> idA{};
  std::array<std::int16_t, 4> idB{};
};

// The prism GJK alone, no fallback. cache (optional, in/out) seeds the simplex and
// receives this query's simplex (emptied unless kSeparated); without it the search starts
// along the centroid offset. Thread-safe (no shared state), no allocation.
PrismGjkResult prismGjk(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                        const Pose& pose2, PrismGjkCache* cache = nullptr);

// Closest points for any pair: the prism GJK for separated prisms, the separating axes
// (prismSeparatingAxis) for touching or overlapping ones, Bullet's GJK/EPA (closestPoints) if
// the prism GJK does not certify. valid = false only if Bullet fails as well.
ClosestPoints prismClosestPoints(const ConvexHull& hull1, const Pose& pose1,
                                 const ConvexHull& hull2, const Pose& pose2,
                                 PrismGjkCache* cache = nullptr);

// The separating-axis test over both prisms' face normals and the cross products of their
// edge directions, each axis taken both ways: the exact penetration depth of two convex
// polytopes (distance < 0) and its axis, the normal from body 2 towards body 1; for separated
// prisms a lower bound on the distance. Points: the centroids of the two support features
// along the axis, at a common lateral position, so that pointOn1 - pointOn2 = distance *
// normal. prismClosestPoints uses it for touching and overlapping prisms (about 15,000
// instructions for the paper's templates against ~45,000 for Bullet's EPA), and as the last resort
// when Bullet fails. valid = false only for non-finite poses.
ClosestPoints prismSeparatingAxis(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                                  const Pose& pose2);

// What prismClosestPoints returns for a pair known to overlap (e.g. its last distance plus
// what both bodies moved since is below zero, so that the prism GJK could only report
// kTouching): the separating axes without the GJK's attempt, and the cache emptied as that
// attempt would have left it. Bitwise the same answer and cache as prismClosestPoints for
// overlapping prisms that the GJK reports touching; the rare ones it does not certify either
// way (5 of 85,806 overlapping queries in 272 steps of the bench bed) went to Bullet's EPA
// there and get the separating axes here. For prisms that are in fact apart, a lower bound on
// their distance.
ClosestPoints prismOverlapPoints(const ConvexHull& hull1, const Pose& pose1,
                                 const ConvexHull& hull2, const Pose& pose2,
                                 PrismGjkCache* cache = nullptr);

// The same without prebuilt hulls: the (rare) fallback builds temporary Bullet hulls.
ClosestPoints prismClosestPoints(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                                 const Pose& pose2, PrismGjkCache* cache = nullptr);

}  // namespace claydem::geometry
