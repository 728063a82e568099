// Broad phase: a dynamic AABB tree over the bodies (our class around Bullet's btDbvt,
// STYLE 1; this header shows Eigen types only). Each body has one leaf; moving a body
// refits its leaf; overlappingPairs() returns every pair of leaves whose boxes intersect,
// as (i < j), sorted by (i, j), and overlapping(box) every leaf a box intersects, sorted, so
// neither ever depends on the tree's shape.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "geometry/types.hpp"

namespace claydem::geometry {

struct Aabb {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
};

// The world-frame box of a point set (a prism's vertices under a pose), grown by `margin`
// on every side [nm].
Aabb boundingBox(const std::vector<Vec3>& bodyVertices, const Pose& pose, double margin);

class AabbTree {
 public:
  AabbTree();
  ~AabbTree();
  AabbTree(const AabbTree&) = delete;
  AabbTree& operator=(const AabbTree&) = delete;

  // Sets body i's box (inserting leaves 0..i if the tree is smaller).
  void set(int body, const Aabb& box);
  int size() const;
  // Every pair (i < j) whose boxes intersect, sorted by (i, j).
  std::vector<std::pair<int, int>> overlappingPairs() const;
  // Every body whose box intersects `box`, in increasing order, into `out` (cleared first).
  // Reads the tree only: safe to call from several threads at once between set() calls.
  void overlapping(const Aabb& box, std::vector<int>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace claydem::geometry
