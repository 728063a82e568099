// Adapter to Bullet's convex hulls and GJK/EPA (STYLE 1: the only place that includes
// Bullet; this header shows Eigen types only).
//
// Convention (stated once, here, and used everywhere): for a pair (1, 2) the unit normal
// points from body 2 towards body 1, and a negative distance means penetration (Bullet's
// btDiscreteCollisionDetectorInterface convention).
#pragma once

#include <memory>

#include "geometry/prism.hpp"
#include "geometry/types.hpp"

namespace claydem::geometry {

// Closest points between two placed convex solids.
struct ClosestPoints {
  double distance = 0;           // signed: > 0 gap, < 0 penetration depth [nm]
  Vec3 pointOn1 = Vec3::Zero();  // world frame [nm]
  Vec3 pointOn2 = Vec3::Zero();  // world frame [nm]
  Vec3 normal = Vec3::UnitZ();   // unit, from body 2 towards body 1
  bool valid = false;            // false if GJK/EPA failed (never silently wrong)
};

// One convex hull per platelet template, shared by every body of that template. Built
// with a collision margin of exactly zero, so distances are those of the prisms themselves
// (bullet_hull.cpp). Keeps a pointer to the prism, which must outlive the hull.
class ConvexHull {
 public:
  explicit ConvexHull(const Prism& prism);
  ~ConvexHull();
  ConvexHull(ConvexHull&&) noexcept;
  ConvexHull& operator=(ConvexHull&&) noexcept;
  ConvexHull(const ConvexHull&) = delete;
  ConvexHull& operator=(const ConvexHull&) = delete;

  const Prism& prism() const { return *prism_; }
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  const Prism* prism_;
  std::unique_ptr<Impl> impl_;
};

// GJK distance, or EPA penetration when the solids overlap. Thread-safe: every call uses
// its own Bullet solver objects. Every answer is checked (distance against the slab
// separation along the normal, points on the solids); a failed check is retried with the
// bodies swapped, then reported as valid = false.
ClosestPoints closestPoints(const ConvexHull& hull1, const Pose& pose1, const ConvexHull& hull2,
                            const Pose& pose2);

}  // namespace claydem::geometry
