#include "engine/core/relaxation/body_approach.hpp"

#include <algorithm>
#include <vector>

#include "engine/core/relaxation/approach_limiter.hpp"

namespace claydem::engine {

void limitBodyApproach(const StepView& view, const Configuration& config, std::size_t i, double h,
                       Vec3& v, Vec3& omega) {
  const IntegratorConfig& ic = view.params.integrator;
  const double dm = view.params.interaction.mechanicalGap;
  const int templateId = config.templateIds[i];
  const PlateletTemplate& tmpl = view.library[templateId];
  const Vec3 c = config.positions[i];
  thread_local std::vector<Vec3> world;
  thread_local std::vector<ApproachPlane> planes;
  planes.clear();
  // The load the landing compression must carry [pN].
  const double load =
      std::max(view.loads.force[i].norm(), view.loads.torque[i].norm() / tmpl.boundingRadius);
  if (view.params.walls) {
    const double wallK = view.wallContact[static_cast<std::size_t>(templateId)].normalStiffness;
    for (const Wall wall : kWalls) {
      if (!wallExists(view.box, wall)) continue;
      const physics::WallPlane plane = wallPlane(view.box, wall);
      if (plane.distance(c) - tmpl.boundingRadius > dm + ic.freeStep) continue;
      ApproachPlane a;
      a.normal = plane.normal;
      a.point = plane.normal * plane.offset;
      a.share = wall == Wall::Top ? 0.5 : 1.0;  // the top wall moves too
      a.landing = load / wallK;
      planes.push_back(a);
    }
  }
  for (int e = view.bodyPairStart[i]; e < view.bodyPairStart[i + 1]; ++e) {
    const int entry = view.bodyPairs[static_cast<std::size_t>(e)];
    const std::size_t k = static_cast<std::size_t>(entry >> 1);
    if (!view.pairOut[k].evaluated) continue;
    const PairBlockInput& r = view.pairBlock[k];
    const PairRecord& rec = view.pairs[k];
    const double pairK = view.library
                             .pairContact(config.templateIds[static_cast<std::size_t>(rec.body1)],
                                          config.templateIds[static_cast<std::size_t>(rec.body2)])
                             .normalStiffness;
    ApproachPlane a;
    const bool second = (entry & 1) != 0;
    a.normal = second ? Vec3(-r.normal) : r.normal;
    a.point = second ? Vec3(r.pointOn1 - r.image2) : r.pointOn2;  // beside this body
    a.share = 0.5;                                                // both bodies move
    a.landing = load / pairK;
    planes.push_back(a);
  }
  if (planes.empty()) return;
  const Mat3 rot = config.orientations[i].toRotationMatrix();
  const std::vector<Vec3>& body = tmpl.prism->vertices();
  world.resize(body.size());
  for (std::size_t k = 0; k < body.size(); ++k) world[k] = c + rot * body[k];
  limitApproach(planes, world, c, dm, h, v, omega);
}

}  // namespace claydem::engine
