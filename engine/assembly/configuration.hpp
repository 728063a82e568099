// The geometric state of an assembly: which template each platelet uses, where its centroid
// is and how it is oriented, and the box. This is what a state file holds (SPEC 12) and
// what the observables of SPEC 11 are computed from. Lengths in nm (physics/units.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "geometry/prism.hpp"
#include "geometry/types.hpp"

namespace claydem::engine {

// The six walls' inner faces: lower = (xmin, ymin, zmin), upper = (xmax, ymax, zmax) [nm].
// With `periodic` (box.lateral: periodic) there are no side walls: x and y are periodic with
// periods size().x() and size().y(), the centroids are kept in [lower, upper) along them, and
// the floor and the top wall bound z as always.
struct Box {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
  bool periodic = false;

  Vec3 size() const { return upper - lower; }
  double volume() const { return size().prod(); }
  double crossSection() const { return size().x() * size().y(); }  // normal to z [nm^2]
  double height() const { return size().z(); }

  // The periodic image of a separation d closest to zero: d itself without periodicity;
  // else d minus the multiple of each period that brings d.x, d.y into [-L/2, L/2].
  Vec3 minimumImage(const Vec3& d) const {
    if (!periodic) return d;
    Vec3 out = d;
    for (int a = 0; a < 2; ++a) {
      const double period = upper[a] - lower[a];
      out[a] -= period * std::nearbyint(d[a] / period);
    }
    return out;
  }
  // A centroid moved back into the cell [lower, upper) along x and y (periodic only); true if
  // it was outside.
  bool wrap(Vec3& x) const {
    if (!periodic) return false;
    bool moved = false;
    for (int a = 0; a < 2; ++a) {
      const double period = upper[a] - lower[a];
      if (x[a] >= lower[a] && x[a] < upper[a]) continue;
      x[a] -= period * std::floor((x[a] - lower[a]) / period);
      // Round-off can leave x at upper (x slightly below lower); the cell is half-open.
      if (x[a] >= upper[a]) x[a] = lower[a];
      moved = true;
    }
    return moved;
  }
};

// The narrowest periodic cell [nm] in which every pair has one image within reach, the
// nearest (Box::minimumImage of the centroids): two broad-phase boxes, each up to 2 R_b +
// cut-off + skin wide, cannot meet across a period, and the centroids of a candidate pair
// (at most 2 R_b + cut-off + skin apart when their boxes were computed, then skin/2 of travel
// each) stay within half a period. R_b the largest bounding radius of the templates.
inline double periodicMinimumWidth(double largestBoundingRadius, double cutoff, double skin) {
  return 4.0 * largestBoundingRadius + 2.0 * cutoff + 4.0 * skin;
}

struct Configuration {
  std::vector<int> templateIds;    // index into the template list, per platelet
  std::vector<Vec3> positions;     // centroids, world frame [nm]
  std::vector<Quat> orientations;  // unit quaternions, body -> world
  Box box;

  std::size_t size() const { return positions.size(); }
  Pose pose(std::size_t i) const { return Pose{positions[i], orientations[i]}; }
  // The platelet normal n = R e_z (SPEC 2: n and -n describe the same platelet).
  Vec3 normal(std::size_t i) const { return orientations[i] * Vec3::UnitZ(); }
};

}  // namespace claydem::engine
