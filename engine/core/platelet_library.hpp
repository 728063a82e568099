// The platelet templates of an assembly with everything the hot loop reads per body: the
// shared Bullet hull, the true mass and inertia from the exact prism (SPEC 2), the weight
// from the buoyant density, and the radii used for bounds and contact stiffness.
#pragma once

#include <memory>
#include <vector>

#include "geometry/bullet_hull.hpp"
#include "geometry/prism.hpp"
#include "physics/pair_interaction.hpp"

namespace claydem::engine {

struct PlateletTemplate {
  const geometry::Prism* prism = nullptr;
  std::unique_ptr<geometry::ConvexHull> hull;  // shared by every body of this template
  double mass = 0;                             // inertial density * volume [ag]
  Mat3 inertia = Mat3::Zero();                 // about the centroid, body frame [ag nm^2]
  Mat3 inverseInertia = Mat3::Zero();
  double maxInertia = 0;      // largest principal moment [ag nm^2]
  double weight = 0;          // buoyant density * volume * g [pN]
  double boundingRadius = 0;  // [nm]
  double contactRadius = 0;   // R_k of K_n = 2 E R (SPEC 8) [nm]
};

class PlateletLibrary {
 public:
  PlateletLibrary(std::vector<geometry::Prism> prisms, double inertialDensity,
                  double buoyantDensity, double gravity, physics::ContactRadius radius);
  PlateletLibrary(const PlateletLibrary&) = delete;
  PlateletLibrary& operator=(const PlateletLibrary&) = delete;

  int size() const { return static_cast<int>(prisms_.size()); }
  const std::vector<geometry::Prism>& prisms() const { return prisms_; }
  const PlateletTemplate& operator[](int id) const {
    return templates_[static_cast<std::size_t>(id)];
  }
  // Contact parameters of a template pair, computed once (Eq. 16).
  const physics::ContactParams& pairContact(int a, int b) const {
    return pairContact_[static_cast<std::size_t>(a * size() + b)];
  }
  void setPairContacts(const physics::InteractionParams& params);

 private:
  std::vector<geometry::Prism> prisms_;
  std::vector<PlateletTemplate> templates_;
  std::vector<physics::ContactParams> pairContact_;
};

}  // namespace claydem::engine
