// Per-body arrays of a simulation (SoA, one entry per platelet, in body order):
//  - BodyMotion: the integrator's state, carried from step to step and saved in checkpoints;
//  - BodyLoads: what acts on each body this step, gathered in a fixed order (pairs in
//    increasing pair index, then the walls, then gravity), so that sums are bitwise equal
//    for any number of OpenMP threads.
#pragma once

#include <vector>

#include "engine/core/walls.hpp"
#include "geometry/types.hpp"

namespace claydem::engine {

using Vec6 = Eigen::Matrix<double, 6, 1>;  // (translation, rotation)
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct BodyMotion {
  std::vector<Vec3> velocity;         // centroid velocity [nm/ns]
  std::vector<Vec3> angularVelocity;  // [rad/ns]
  std::vector<Vec3> angularMomentum;  // world, about the centroid (dynamic mode) [ag nm^2/ns]
  std::vector<Vec3> lastDisplacement, lastRotation;  // the last step's [nm], [rad]
  std::vector<double> travel;                        // sum over steps of |dx| + |dtheta| R_b [nm]
  // The pose at which the body's broad-phase box was last computed (Simulation::refitBoxes).
  std::vector<Vec3> boxPosition;  // [nm]
  std::vector<Quat> boxOrientation;
  // The capped and density-scaling relaxations: translational mass per axis [ag] and
  // scalar rotational inertia [ag nm^2] of the last step.
  std::vector<Vec3> scaledMass;
  std::vector<double> scaledInertia;
  // The block relaxations: the last step's 6x6 mass (translation, rotation) [ag, ag nm^2];
  // empty for the others (288 bytes a body).
  std::vector<Mat6> blockMass;

  void resize(std::size_t n, bool withBlockMass);
};

struct BodyLoads {
  std::vector<Vec3> force, torque;       // on the body; torque about its centroid [pN], [pN nm]
  std::vector<double> scale;             // S_i: sum of the magnitudes of every part [pN]
  std::vector<unsigned char> supported;  // its cluster is carried (SPEC 10; core/clusters.hpp)
  std::vector<unsigned char> inContact;  // a mechanical contact with a pair or a wall
  std::vector<double> clearance;         // lower bound on d_n to the nearest other body [nm]
  std::vector<double> farClearance;      // the same over the pairs not evaluated this step [nm]
  // The capped relaxation's scalar stiffnesses: pairs (any direction) and walls per axis,
  // each counting contacts about to form (docs/engine.md) [pN/nm].
  std::vector<double> pairStiffness;
  std::vector<Vec3> wallStiffness;

  void resize(std::size_t n);
};

// What the integrator reports per body this step, reduced into StepStats.
struct BodyStepReport {
  std::vector<double> displacement;  // largest point displacement, |dx| + |dtheta| R_b [nm]
  std::vector<double> kinetic;       // with the true masses [zJ]
  std::vector<double> massRatio;     // scaled / true translational mass, mean over axes

  void resize(std::size_t n);
};

}  // namespace claydem::engine
