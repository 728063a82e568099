#include "engine/core/walls.hpp"

#include "engine/core/wall_contacts.hpp"

namespace claydem::engine {

const char* toString(Wall w) {
  switch (w) {
    case Wall::XMin:
      return "x_min";
    case Wall::XMax:
      return "x_max";
    case Wall::YMin:
      return "y_min";
    case Wall::YMax:
      return "y_max";
    case Wall::Floor:
      return "floor";
    case Wall::Top:
      return "top";
  }
  return "?";
}

physics::WallPlane wallPlane(const Box& box, Wall w) {
  physics::WallPlane p;
  const int axis = wallAxis(w);
  const bool upper = wallIndex(w) % 2 == 1;
  p.normal = Vec3::Zero();
  p.normal[axis] = upper ? -1.0 : 1.0;
  p.offset = upper ? -box.upper[axis] : box.lower[axis];
  return p;
}

BodyWallLoads evaluateBodyWalls(const Box& box, const std::vector<Vec3>& world,
                                const Vec3& centroid, const physics::WallContactParams& params,
                                const physics::BodyStep& lastStep, WallContacts& contacts,
                                std::size_t i) {
  BodyWallLoads loads;
  for (const Wall w : kWalls) {
    if (!contacts.near(i, w)) continue;
    physics::WallContactForce& f = contacts.outputEntry(i, w);
    f = physics::evaluateWallContact(world, wallPlane(box, w), params, lastStep,
                                     contacts.historyEntry(i, w));
    if (!f.contact) continue;
    loads.force += f.force;
    loads.torque += (f.point - centroid).cross(f.force);
    loads.scale += f.force.norm();
    loads.touching = true;
  }
  return loads;
}

}  // namespace claydem::engine
