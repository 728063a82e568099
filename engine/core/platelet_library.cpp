#include "engine/core/platelet_library.hpp"

#include <Eigen/Eigenvalues>

namespace claydem::engine {

PlateletLibrary::PlateletLibrary(std::vector<geometry::Prism> prisms, double inertialDensity,
                                 double buoyantDensity, double gravity,
                                 physics::ContactRadius radius)
    : prisms_(std::move(prisms)) {
  templates_.resize(prisms_.size());
  for (std::size_t k = 0; k < prisms_.size(); ++k) {
    const geometry::Prism& prism = prisms_[k];
    PlateletTemplate& t = templates_[k];
    t.prism = &prism;
    t.hull = std::make_unique<geometry::ConvexHull>(prism);
    const geometry::MassProperties& mp = prism.massProperties();
    t.mass = inertialDensity * mp.volume;
    t.inertia = inertialDensity * mp.inertia;
    t.inverseInertia = t.inertia.inverse();
    t.maxInertia = Eigen::SelfAdjointEigenSolver<Mat3>(t.inertia).eigenvalues().maxCoeff();
    t.weight = buoyantDensity * mp.volume * gravity;
    t.boundingRadius = prism.boundingRadius();
    switch (radius) {
      case physics::ContactRadius::EqualVolumeSphere:
        t.contactRadius = prism.equalVolumeSphereRadius();
        break;
      case physics::ContactRadius::HalfThickness:
        t.contactRadius = prism.halfThickness();
        break;
      case physics::ContactRadius::EqualAreaDisc:
        t.contactRadius = prism.equalAreaDiscRadius();
        break;
    }
  }
}

void PlateletLibrary::setPairContacts(const physics::InteractionParams& params) {
  const int n = size();
  pairContact_.assign(static_cast<std::size_t>(n * n), {});
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      pairContact_[static_cast<std::size_t>(a * n + b)] = physics::pairContactParams(
          params, prisms_[static_cast<std::size_t>(a)], prisms_[static_cast<std::size_t>(b)]);
    }
  }
}

}  // namespace claydem::engine
