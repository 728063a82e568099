#include "engine/core/body_state.hpp"

namespace claydem::engine {

void BodyMotion::resize(std::size_t n, bool withBlockMass) {
  velocity.assign(n, Vec3::Zero());
  angularVelocity.assign(n, Vec3::Zero());
  angularMomentum.assign(n, Vec3::Zero());
  lastDisplacement.assign(n, Vec3::Zero());
  lastRotation.assign(n, Vec3::Zero());
  travel.assign(n, 0.0);
  boxPosition.assign(n, Vec3::Zero());
  boxOrientation.assign(n, Quat::Identity());
  scaledMass.assign(n, Vec3::Zero());
  scaledInertia.assign(n, 0.0);
  blockMass.assign(withBlockMass ? n : 0, Mat6::Zero());
}

void BodyLoads::resize(std::size_t n) {
  force.assign(n, Vec3::Zero());
  torque.assign(n, Vec3::Zero());
  scale.assign(n, 0.0);
  supported.assign(n, 0);
  inContact.assign(n, 0);
  clearance.assign(n, 0.0);
  farClearance.assign(n, 0.0);
  pairStiffness.assign(n, 0.0);
  wallStiffness.assign(n, Vec3::Zero());
}

void BodyStepReport::resize(std::size_t n) {
  displacement.assign(n, 0.0);
  kinetic.assign(n, 0.0);
  massRatio.assign(n, 1.0);
}

}  // namespace claydem::engine
