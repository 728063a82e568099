// The geometric state of an assembly: which template each platelet uses, where its centroid
// is and how it is oriented, and the box. This is what a state file holds (SPEC 12) and
// what the observables of SPEC 11 are computed from. Lengths in nm (physics/units.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/prism.hpp"
#include "geometry/types.hpp"

namespace claydem::engine {

// The six walls' inner faces: lower = (xmin, ymin, zmin), upper = (xmax, ymax, zmax) [nm].
struct Box {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();

  Vec3 size() const { return upper - lower; }
  double volume() const { return size().prod(); }
  double crossSection() const { return size().x() * size().y(); }  // normal to z [nm^2]
  double height() const { return size().z(); }
};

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
