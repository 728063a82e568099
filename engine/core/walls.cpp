#include "engine/core/walls.hpp"

#include <limits>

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
                                const Vec3& centroid, double boundingRadius, double reach,
                                const physics::WallContactParams& params,
                                const physics::BodyStep& lastStep,
                                PerWall<physics::WallContactHistory>& history,
                                PerWall<physics::WallContactForce>& out) {
  BodyWallLoads loads;
  for (const Wall w : kWalls) {
    const physics::WallPlane plane = wallPlane(box, w);
    physics::WallContactForce& f = out[w];
    const double bound = wallExists(box, w) ? plane.distance(centroid) - boundingRadius
                                            : std::numeric_limits<double>::infinity();
    if (bound > reach) {
      f = physics::WallContactForce{};
      f.gap = bound;  // a lower bound
      history[w] = {};
      continue;
    }
    f = physics::evaluateWallContact(world, plane, params, lastStep, history[w]);
    if (!f.contact) continue;
    loads.force += f.force;
    loads.torque += (f.point - centroid).cross(f.force);
    loads.scale += f.force.norm();
    loads.touching = true;
  }
  return loads;
}

}  // namespace claydem::engine
