#include "engine/core/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/checkpoint/byte_stream.hpp"

namespace claydem::engine {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// q <- exp(theta) q for a rotation vector theta [rad], renormalised.
Quat rotated(const Quat& q, const Vec3& theta) {
  const double angle = theta.norm();
  if (!(angle > 0)) return q;
  Quat out = Quat(Eigen::AngleAxisd(angle, theta / angle)) * q;
  out.normalize();
  return out;
}

physics::ContactParams wallContactOf(const physics::InteractionParams& p, double radius,
                                     double friction) {
  const double r = physics::effectiveRadius(radius, kInfinity);
  if (p.normalStiffness > 0) {
    return physics::contactParamsFromNormalStiffness(p.normalStiffness, p.stiffnessRatio, r,
                                                     friction, 0.0);
  }
  return physics::contactParamsFromModulus(p.contactModulus, p.stiffnessRatio, r, friction, 0.0);
}

}  // namespace

Simulation::Simulation(std::vector<geometry::Prism> templates, Configuration initial,
                       const SimulationParams& params)
    : library_(std::move(templates), params.inertialDensity, params.buoyantDensity,
               params.integrator.gravity, params.interaction.contactRadius),
      config_(std::move(initial)),
      params_(params),
      medium_(params.medium) {
  library_.setPairContacts(params_.interaction);
  const std::size_t n = config_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int id = config_.templateIds[i];
    if (id < 0 || id >= library_.size()) {
      throw std::invalid_argument("platelet " + std::to_string(i) + " refers to template " +
                                  std::to_string(id) + ", but there are " +
                                  std::to_string(library_.size()));
    }
  }
  velocity_.assign(n, Vec3::Zero());
  angularVelocity_.assign(n, Vec3::Zero());
  angularMomentum_.assign(n, Vec3::Zero());
  lastDisplacement_.assign(n, Vec3::Zero());
  lastRotation_.assign(n, Vec3::Zero());
  travel_.assign(n, 0.0);
  travelAtRebuild_.assign(n, 0.0);
  scaledMass_.resize(n);
  scaledInertia_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    scaledMass_[i] = Vec3::Constant(library_[config_.templateIds[i]].mass);
    scaledInertia_[i] = library_[config_.templateIds[i]].maxInertia;
  }
  wallHistory_.assign(n, {});
  wallOut_.assign(n, {});

  for (int t = 0; t < library_.size(); ++t) {
    const physics::ContactParams c =
        wallContactOf(params_.interaction, library_[t].contactRadius, params_.wallFriction);
    physics::WallContactParams w;
    w.normalStiffness = c.normalStiffness;
    w.shearStiffness = c.shearStiffness;
    w.friction = params_.wallFriction;
    w.gap = params_.interaction.mechanicalGap;
    wallContact_.push_back(w);
  }

  // The step (docs/engine.md). Quasi-static: a free body starting from rest would fall
  // 2 free_step in one step under full gravity, so free fall reaches the displacement cap
  // within a few steps; inertia scaling makes every interacting body stable at this step.
  // Dynamic: a tenth of the contact period of the lightest body on its stiffest contact.
  const IntegratorConfig& ic = params_.integrator;
  if (ic.timeStep > 0) {
    dt_ = ic.timeStep;
  } else if (ic.mode == IntegratorMode::QuasiStatic) {
    dt_ = ic.gravity > 0 ? std::sqrt(4.0 * ic.freeStep / ic.gravity) : 1e4;
  } else {
    double minMass = kInfinity, maxStiffness = 0;
    for (int t = 0; t < library_.size(); ++t) {
      minMass = std::min(minMass, library_[t].mass);
      for (int u = 0; u < library_.size(); ++u) {
        maxStiffness = std::max(maxStiffness, library_.pairContact(t, u).normalStiffness);
      }
    }
    dt_ = 0.1 * 2.0 * std::sqrt(minMass / maxStiffness);
  }
}

void Simulation::setAngularVelocity(std::size_t body, const Vec3& omega) {
  angularVelocity_[body] = omega;
  const Mat3 r = config_.orientations[body].toRotationMatrix();
  angularMomentum_[body] = r * library_[config_.templateIds[body]].inertia * r.transpose() * omega;
}

physics::WallPlane Simulation::wallPlane(int wall) const {
  const Box& b = config_.box;
  physics::WallPlane p;
  const int axis = wall / 2;
  const bool upper = wall % 2 == 1;
  p.normal = Vec3::Zero();
  p.normal[axis] = upper ? -1.0 : 1.0;
  p.offset = upper ? -b.upper[axis] : b.lower[axis];
  return p;
}

void Simulation::rebuildPairs() {
  const std::size_t n = config_.size();
  const double margin = 0.5 * (params_.interaction.cutoff + params_.integrator.skin);
  for (std::size_t i = 0; i < n; ++i) {
    const geometry::Prism& prism = *library_[config_.templateIds[i]].prism;
    tree_.set(static_cast<int>(i),
              geometry::boundingBox(prism.vertices(), config_.pose(i), margin));
  }
  const std::vector<std::pair<int, int>> candidates = tree_.overlappingPairs();

  // Merge with the old records (both sorted by (i, j)): histories and caches survive.
  std::vector<PairRecord> merged;
  merged.reserve(candidates.size());
  std::size_t old = 0;
  for (const auto& [i, j] : candidates) {
    while (old < pairs_.size() &&
           std::make_pair(pairs_[old].body1, pairs_[old].body2) < std::make_pair(i, j)) {
      ++old;
    }
    if (old < pairs_.size() && pairs_[old].body1 == i && pairs_[old].body2 == j) {
      merged.push_back(pairs_[old]);
    } else {
      PairRecord r;
      r.body1 = i;
      r.body2 = j;
      merged.push_back(r);
    }
  }
  pairs_ = std::move(merged);
  pairOut_.assign(pairs_.size(), PairResult{});

  // CSR lists: each body's pairs in increasing k.
  bodyPairStart_.assign(n + 1, 0);
  for (const PairRecord& r : pairs_) {
    ++bodyPairStart_[static_cast<std::size_t>(r.body1) + 1];
    ++bodyPairStart_[static_cast<std::size_t>(r.body2) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) bodyPairStart_[i + 1] += bodyPairStart_[i];
  bodyPairs_.assign(static_cast<std::size_t>(bodyPairStart_[n]), 0);
  std::vector<int> fill(bodyPairStart_.begin(), bodyPairStart_.end() - 1);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const PairRecord& r = pairs_[k];
    bodyPairs_[static_cast<std::size_t>(fill[static_cast<std::size_t>(r.body1)]++)] =
        static_cast<int>(2 * k);
    bodyPairs_[static_cast<std::size_t>(fill[static_cast<std::size_t>(r.body2)]++)] =
        static_cast<int>(2 * k + 1);
  }
  travelAtRebuild_ = travel_;
  needRebuild_ = false;
}

void Simulation::computePairs() {
  const physics::InteractionParams& ip = params_.interaction;
  const long long count = static_cast<long long>(pairs_.size());
  std::vector<unsigned char> failed(pairs_.size(), 0);
#pragma omp parallel for schedule(dynamic, 32)
  for (long long kk = 0; kk < count; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    PairRecord& rec = pairs_[k];
    PairResult& out = pairOut_[k];
    out = PairResult{};
    const std::size_t i = static_cast<std::size_t>(rec.body1);
    const std::size_t j = static_cast<std::size_t>(rec.body2);
    if (rec.known) {
      const double moved = (travel_[i] - rec.travel1) + (travel_[j] - rec.travel2);
      const double bound = rec.distance - moved;
      if (bound > ip.cutoff && bound > ip.mechanicalGap) {
        out.distanceBound = bound;  // certainly beyond the cut-off: no narrow phase
        continue;
      }
    }
    const PlateletTemplate& t1 = library_[config_.templateIds[i]];
    const PlateletTemplate& t2 = library_[config_.templateIds[j]];
    const Pose pose1 = config_.pose(i);
    const Pose pose2 = config_.pose(j);
    const geometry::ClosestPoints closest =
        geometry::prismClosestPoints(*t1.hull, pose1, *t2.hull, pose2, &rec.gjk);
    if (!closest.valid) {
      failed[k] = 1;
      continue;
    }
    rec.distance = closest.distance;
    rec.travel1 = travel_[i];
    rec.travel2 = travel_[j];
    rec.known = true;
    out.distanceBound = closest.distance;
    if (closest.distance > ip.cutoff && closest.distance > ip.mechanicalGap) {
      rec.history = physics::ContactHistory{};
      continue;
    }
    physics::PairMotion motion;
    motion.displacement1 = lastDisplacement_[i];
    motion.rotation1 = lastRotation_[i];
    motion.displacement2 = lastDisplacement_[j];
    motion.rotation2 = lastRotation_[j];
    const physics::ContactParams& contact =
        library_.pairContact(config_.templateIds[i], config_.templateIds[j]);
    const physics::PairStepForces f = physics::evaluatePairStep(
        {t1.prism, pose1}, {t2.prism, pose2}, closest, medium_, ip, contact, motion, rec.history);
    out.evaluated = true;
    out.interacting = f.interacting;
    out.contact = f.contact;
    out.theta = f.theta;
    out.stiffness = f.stiffness;
    // A pair that can close the gap to contact within one step (both bodies moving at the
    // in-contact cap) counts its contact spring in the inertia scaling already, so the step
    // that makes the contact is as stable as the ones after it; otherwise a stiff contact
    // (K_n above the DLVO stiffness) makes bodies chatter in and out of contact
    // (docs/engine.md, "Inertia scaling").
    const double reachStep = params_.integrator.nearStepFraction * ip.mechanicalGap;
    if (!f.contact && closest.distance < ip.mechanicalGap + 2.0 * reachStep) {
      out.stiffness += contact.normalStiffness;
    }
    out.overlap = f.contact ? ip.mechanicalGap - closest.distance : 0.0;
    out.force1 = f.force1;
    out.torque1 = f.torque1;
    out.torque2 = f.torque2;
    // The force scale of the unbalanced-force ratio: every part counts, so a pair at rest
    // between repulsion and attraction is not mistaken for an unloaded one.
    out.forceMagnitude =
        f.doubleLayer.force.norm() + f.vanDerWaals.force.norm() + f.mechanical.force.norm();
  }
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (failed[k]) {
      std::ostringstream msg;
      msg << "step " << steps_ << ": the distance between platelets " << pairs_[k].body1 << " and "
          << pairs_[k].body2 << " could not be computed (GJK/EPA failed)";
      throw std::runtime_error(msg.str());
    }
  }
}

void Simulation::integrateBodies(double topWallStep) {
  const std::size_t n = config_.size();
  const IntegratorConfig& ic = params_.integrator;
  const bool dynamic = ic.mode == IntegratorMode::Dynamic;
  const double dt = dt_;
  const double dm = params_.interaction.mechanicalGap;
  // Walls are evaluated for a body within reach of touching in one step (docs/engine.md).
  const double wallContactReach = params_.integrator.nearStepFraction * dm;
  const double wallReach = std::max(dm, 2.0 * wallContactReach);

  std::vector<double> ratio(n, 0.0), netForce(n, 0.0), scaleOf(n, 0.0), disp(n, 0.0),
      massRatio(n, 1.0), kinetic(n, 0.0);
  std::vector<unsigned char> interacts(n, 0);

#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < static_cast<long long>(n); ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const PlateletTemplate& tmpl = library_[config_.templateIds[i]];
    const Vec3 c = config_.positions[i];
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    // Pair stiffness (any direction) and wall stiffness per axis (the walls' normals are the
    // box axes): the inertia scaling of the translation is per axis, so a body beside a
    // frictionless side wall still falls or slides along it at its own pace.
    double stiffness = 0, scale = 0, clearance = kInfinity;
    Vec3 wallStiffness = Vec3::Zero();
    bool touching = false;

    // Pairs, in increasing pair index (a fixed order for any thread count).
    for (int e = bodyPairStart_[i]; e < bodyPairStart_[i + 1]; ++e) {
      const int entry = bodyPairs_[static_cast<std::size_t>(e)];
      const PairResult& r = pairOut_[static_cast<std::size_t>(entry >> 1)];
      clearance = std::min(clearance, r.distanceBound);
      if (!r.evaluated) continue;
      if (entry & 1) {
        force -= r.force1;
        torque += r.torque2;
      } else {
        force += r.force1;
        torque += r.torque1;
      }
      stiffness += r.stiffness;
      scale += r.forceMagnitude;
      touching = touching || r.interacting;
    }

    // Walls: mechanical contact from the penetrating vertices (SPEC 9).
    thread_local std::vector<Vec3> world;
    if (params_.walls) {
      const physics::WallContactParams& wp =
          wallContact_[static_cast<std::size_t>(config_.templateIds[i])];
      const Mat3 rot = config_.orientations[i].toRotationMatrix();
      const std::vector<Vec3>& body = tmpl.prism->vertices();
      world.resize(body.size());
      for (std::size_t v = 0; v < body.size(); ++v) world[v] = c + rot * body[v];
      for (int w = 0; w < 6; ++w) {
        const physics::WallPlane plane = wallPlane(w);
        physics::WallContactForce& out = wallOut_[i][static_cast<std::size_t>(w)];
        if (plane.distance(c) - tmpl.boundingRadius > wallReach) {
          out = physics::WallContactForce{};
          out.gap = plane.distance(c) - tmpl.boundingRadius;  // a lower bound
          wallHistory_[i][static_cast<std::size_t>(w)] = {};
          continue;
        }
        const Vec3 slip = lastDisplacement_[i];
        out = physics::evaluateWallContact(world, plane, wp, slip,
                                           wallHistory_[i][static_cast<std::size_t>(w)]);
        if (!out.contact) {
          // Within one step of touching (the body at the in-contact cap, the top wall at
          // its servo cap): count the spring already, as for pairs (docs/engine.md).
          if (out.gap < 2.0 * wallContactReach) wallStiffness[w / 2] += wp.normalStiffness;
          continue;
        }
        force += out.force;
        torque += (out.point - c).cross(out.force);
        wallStiffness[w / 2] += wp.normalStiffness;
        scale += out.force.norm();
        touching = true;
      }
    }

    // Gravity with the buoyant density, along -z.
    force.z() -= tmpl.weight;
    scale += tmpl.weight;

    interacts[i] = touching ? 1 : 0;
    netForce[i] = force.norm();
    scaleOf[i] = scale;
    ratio[i] = scale > 0
                   ? std::max(force.norm() / scale, torque.norm() / (scale * tmpl.boundingRadius))
                   : 0.0;

    Vec3& v = velocity_[i];
    Vec3& omega = angularVelocity_[i];
    Quat& q = config_.orientations[i];
    Vec3 step = Vec3::Zero(), turn = Vec3::Zero();
    if (dynamic) {
      const double vOld2 = tmpl.mass * v.squaredNorm() + omega.dot(angularMomentum_[i]);
      v += force / tmpl.mass * dt;
      angularMomentum_[i] += torque * dt;
      // omega from L at the half-step orientation: second-order accurate for a tumbling
      // body (the start-of-step orientation drifts the energy to first order).
      const Mat3 rot = q.toRotationMatrix();
      const Vec3 start = rot * tmpl.inverseInertia * rot.transpose() * angularMomentum_[i];
      const Mat3 half = rotated(q, 0.5 * dt * start).toRotationMatrix();
      omega = half * tmpl.inverseInertia * half.transpose() * angularMomentum_[i];
      step = v * dt;
      turn = omega * dt;
      const double vNew2 = tmpl.mass * v.squaredNorm() + omega.dot(angularMomentum_[i]);
      kinetic[i] = 0.25 * (vOld2 + vNew2);
    } else {
      const double s = ic.stiffnessSafety;
      Vec3 mass;
      for (int a = 0; a < 3; ++a)
        mass[a] = std::max(tmpl.mass, s * (stiffness + wallStiffness[a]) * dt * dt);
      // A wall contact also resists turning, whatever its normal.
      const double turning = stiffness + wallStiffness.sum();
      const double inertia = std::max(
          tmpl.maxInertia, s * turning * tmpl.boundingRadius * tmpl.boundingRadius * dt * dt);
      massRatio[i] = mass.sum() / (3.0 * tmpl.mass);
      // The scaled inertia changes from step to step with the stiffness. When it grows, carry
      // momentum rather than velocity across the change, so that a body entering a stiffer
      // region slows down instead of gaining kinetic energy; when it shrinks keep the
      // velocity (momentum would speed it up). Kinetic energy never grows (docs/engine.md).
      for (int a = 0; a < 3; ++a) v[a] *= std::min(1.0, scaledMass_[i][a] / mass[a]);
      omega *= std::min(1.0, scaledInertia_[i] / inertia);
      scaledMass_[i] = mass;
      scaledInertia_[i] = inertia;
      Vec3 fd, md;
      for (int a = 0; a < 3; ++a) {
        fd[a] = force[a] - ic.localDamping * std::abs(force[a]) * sign(v[a]);
        md[a] = torque[a] - ic.localDamping * std::abs(torque[a]) * sign(omega[a]);
      }
      v += fd.cwiseQuotient(mass) * dt;
      omega += md / inertia * dt;
      // Displacement cap (docs/engine.md): no point of the body moves more than `cap`.
      const double cap = std::clamp(0.5 * (clearance - dm), ic.nearStepFraction * dm, ic.freeStep);
      const double move = (v.norm() + omega.norm() * tmpl.boundingRadius) * dt;
      if (move > cap) {
        v *= cap / move;
        omega *= cap / move;
      }
      // Approach to a wall the body does not touch yet (docs/engine.md): the largest
      // approach of any vertex is at most half the remaining gap to d_m plus the spring
      // compression that balances the load pushing the body, max(|F|, |M|/R_b) / K_n (its
      // weight alone for a falling platelet), so a falling platelet lands softly instead of
      // hitting the floor at free-fall pace, and a body pushed hard can close the gap.
      // Only the approach is slowed: first the translation towards the wall, then, if its
      // turning alone still brings a vertex too close, the rotation. Motion along the wall
      // is kept. (Scaling the whole motion, with the weight as the load, froze a platelet
      // that sat at d_m from a side wall: under the top wall it carried the whole load
      // without passing it on, the runs' p_bottom ~ 1e-3 kPa under 1 MPa.)
      if (params_.walls) {
        const double load = std::max(force.norm(), torque.norm() / tmpl.boundingRadius);
        const double landing =
            load / wallContact_[static_cast<std::size_t>(config_.templateIds[i])].normalStiffness;
        for (int w = 0; w < 6; ++w) {
          const physics::WallContactForce& out = wallOut_[i][static_cast<std::size_t>(w)];
          if (out.contact) continue;
          if (out.gap > dm + ic.freeStep + 2.0 * tmpl.boundingRadius) continue;  // far away
          const double allowed = 0.5 * std::max(out.gap - dm, 0.0) + landing;
          // Approach of vertex k: (-n . v + -n . (omega x (x_k - c))) dt.
          const Vec3 inward = wallPlane(w).normal;
          const double translation = -inward.dot(v) * dt;
          double rotation = -kInfinity;
          for (const Vec3& x : world)
            rotation = std::max(rotation, -inward.dot(omega.cross(x - c)) * dt);
          if (translation + rotation <= allowed) continue;
          if (rotation <= allowed) {
            // Slow the translation towards the wall just enough (it stays >= 0).
            v += inward * ((translation - (allowed - rotation)) / dt);
          } else {
            if (translation > 0) v += inward * (translation / dt);  // no translation towards it
            omega *= (allowed - std::min(translation, 0.0)) / rotation;
          }
        }
      }
      step = v * dt;
      turn = omega * dt;
      const Mat3 rot = q.toRotationMatrix();
      kinetic[i] = 0.5 * (tmpl.mass * v.squaredNorm() +
                          omega.dot(rot * tmpl.inertia * rot.transpose() * omega));
    }
    config_.positions[i] += step;
    q = rotated(q, turn);
    lastDisplacement_[i] = step;
    lastRotation_[i] = turn;
    disp[i] = step.norm() + turn.norm() * tmpl.boundingRadius;
    travel_[i] += disp[i];
  }

  // Reductions in body order.
  StepStats& st = stats_;
  st = StepStats{};
  double sumNet = 0, sumScale = 0, sumMass = 0;
  st.everyBodyInteracts = true;
  st.topWallClearance = kInfinity;
  st.highestPoint = -kInfinity;
  for (std::size_t i = 0; i < n; ++i) {
    sumNet += netForce[i];
    sumScale += scaleOf[i];
    if (ratio[i] > st.maxForceRatio) {
      st.maxForceRatio = ratio[i];
      st.maxRatioBody = static_cast<int>(i);
    }
    st.maxDisplacement = std::max(st.maxDisplacement, disp[i]);
    if (!interacts[i]) {
      st.everyBodyInteracts = false;
      ++st.isolatedBodies;
    }
    st.kineticEnergy += kinetic[i];
    sumMass += massRatio[i];
    st.maxInertiaRatio = std::max(st.maxInertiaRatio, massRatio[i]);
    if (params_.walls) {
      for (int w = 0; w < 6; ++w) {
        const physics::WallContactForce& out = wallOut_[i][static_cast<std::size_t>(w)];
        if (out.contact) {
          st.wallForce[static_cast<std::size_t>(w)] += out.force.dot(wallPlane(w).normal);
          if (w == 5)
            st.topWallStiffness +=
                wallContact_[static_cast<std::size_t>(config_.templateIds[i])].normalStiffness;
        }
      }
      st.topWallClearance = std::min(st.topWallClearance, wallOut_[i][5].gap);
    }
  }
  st.meanForceRatio = sumScale > 0 ? sumNet / sumScale : 0.0;
  st.inertiaRatio = n > 0 ? sumMass / static_cast<double>(n) : 1.0;
  kineticEnergy_ = st.kineticEnergy;
  for (const PairResult& r : pairOut_) {
    st.evaluatedPairs += r.evaluated ? 1 : 0;
    st.interactingPairs += r.interacting ? 1 : 0;
    st.contactPairs += r.contact ? 1 : 0;
  }
  st.candidatePairs = static_cast<int>(pairs_.size());

  // The top wall moves after the forces of this step.
  config_.box.upper.z() += topWallStep;

  double maxTravel = 0;
  for (std::size_t i = 0; i < n; ++i)
    maxTravel = std::max(maxTravel, travel_[i] - travelAtRebuild_[i]);
  if (maxTravel > 0.5 * ic.skin) needRebuild_ = true;
}

void Simulation::step(double topWallStep) {
  stats_.rebuilt = false;
  const bool rebuilt = needRebuild_;
  if (needRebuild_) rebuildPairs();
  computePairs();
  integrateBodies(topWallStep);
  stats_.rebuilt = rebuilt;
  ++steps_;
}

std::vector<PairSample> Simulation::pairSamples() const {
  std::vector<PairSample> out;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const PairResult& r = pairOut_[k];
    if (!r.evaluated) continue;
    PairSample s;
    s.body1 = pairs_[k].body1;
    s.body2 = pairs_[k].body2;
    s.theta = r.theta;
    s.interacting = r.interacting;
    s.contact = r.contact;
    s.force1 = r.force1;
    // The branch at the time of the forces: positions have moved by one step since; use
    // the positions before the step.
    s.branch = (config_.positions[static_cast<std::size_t>(s.body1)] -
                lastDisplacement_[static_cast<std::size_t>(s.body1)]) -
               (config_.positions[static_cast<std::size_t>(s.body2)] -
                lastDisplacement_[static_cast<std::size_t>(s.body2)]);
    out.push_back(s);
  }
  return out;
}

std::vector<WallSample> Simulation::wallSamples() const {
  std::vector<WallSample> out;
  if (!params_.walls) return out;
  for (std::size_t i = 0; i < config_.size(); ++i) {
    for (int w = 0; w < 6; ++w) {
      const physics::WallContactForce& f = wallOut_[i][static_cast<std::size_t>(w)];
      if (!f.contact) continue;
      WallSample s;
      s.body = static_cast<int>(i);
      s.wall = w;
      s.force = f.force;
      s.point = f.point;
      s.centroid = config_.positions[i] - lastDisplacement_[i];
      out.push_back(s);
    }
  }
  return out;
}

double Simulation::highestPoint() const {
  double top = -kInfinity;
  for (std::size_t i = 0; i < config_.size(); ++i) {
    const Mat3 rot = config_.orientations[i].toRotationMatrix();
    for (const Vec3& v : library_[config_.templateIds[i]].prism->vertices()) {
      top = std::max(top, config_.positions[i].z() + rot.row(2).dot(v));
    }
  }
  return top;
}

Vec3 Simulation::linearMomentum() const {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < config_.size(); ++i) {
    p += library_[config_.templateIds[i]].mass * velocity_[i];
  }
  return p;
}

Vec3 Simulation::angularMomentum() const {
  Vec3 l = Vec3::Zero();
  for (std::size_t i = 0; i < config_.size(); ++i) {
    const double m = library_[config_.templateIds[i]].mass;
    // Leapfrog: x^{n+1} = x^n + v^{n+1/2} dt; the conserved combination pairs x^n with
    // v^{n+1/2}, i.e. the position before the last drift.
    const Vec3 x = config_.positions[i] - lastDisplacement_[i];
    l += x.cross(m * velocity_[i]) + angularMomentum_[i];
  }
  return l;
}

double Simulation::contactEnergy() const {
  double e = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const PairResult& r = pairOut_[k];
    if (!r.contact) continue;
    const physics::ContactParams& c =
        library_.pairContact(config_.templateIds[static_cast<std::size_t>(pairs_[k].body1)],
                             config_.templateIds[static_cast<std::size_t>(pairs_[k].body2)]);
    e += 0.5 * c.normalStiffness * r.overlap * r.overlap;
    const physics::ContactHistory& h = pairs_[k].history;
    if (c.shearStiffness > 0) e += 0.5 * h.shearForce.squaredNorm() / c.shearStiffness;
    if (c.rollingStiffness > 0) e += 0.5 * h.rollingMoment.squaredNorm() / c.rollingStiffness;
  }
  return e;
}

// ---------------------------------------------------------------------------------------
// Checkpoints (docs/checkpoints.md).

namespace {

void writeVec3s(checkpoint::ByteWriter& out, const std::vector<Vec3>& v) {
  out.u64(v.size());
  for (const Vec3& x : v) out.vec3(x);
}

void writeDoubles(checkpoint::ByteWriter& out, const std::vector<double>& v) {
  out.u64(v.size());
  for (const double x : v) out.f64(x);
}

void writeInts(checkpoint::ByteWriter& out, const std::vector<int>& v) {
  out.u64(v.size());
  for (const int x : v) out.i32(x);
}

std::vector<Vec3> readVec3s(checkpoint::ByteReader& in, std::size_t expected, const char* what) {
  const std::size_t n = in.count(24);
  if (n != expected) {
    in.fail(std::string(what) + ": " + std::to_string(n) + " entries, expected " +
            std::to_string(expected));
  }
  std::vector<Vec3> v(n);
  for (Vec3& x : v) x = in.vec3();
  return v;
}

std::vector<double> readDoubles(checkpoint::ByteReader& in, std::size_t expected,
                                const char* what) {
  const std::size_t n = in.count(8);
  if (n != expected) {
    in.fail(std::string(what) + ": " + std::to_string(n) + " entries, expected " +
            std::to_string(expected));
  }
  std::vector<double> v(n);
  for (double& x : v) x = in.f64();
  return v;
}

std::vector<int> readInts(checkpoint::ByteReader& in) {
  std::vector<int> v(in.count(4));
  for (int& x : v) x = in.i32();
  return v;
}

void writeWallForce(checkpoint::ByteWriter& out, const physics::WallContactForce& f) {
  out.boolean(f.contact);
  out.vec3(f.force);
  out.vec3(f.point);
  out.f64(f.overlap);
  out.f64(f.gap);
}

physics::WallContactForce readWallForce(checkpoint::ByteReader& in) {
  physics::WallContactForce f;
  f.contact = in.boolean();
  f.force = in.vec3();
  f.point = in.vec3();
  f.overlap = in.f64();
  f.gap = in.f64();
  return f;
}

}  // namespace

void Simulation::saveState(checkpoint::ByteWriter& out) const {
  const std::size_t n = config_.size();
  out.tag("SIM1");
  out.u64(n);
  out.u64(static_cast<std::uint64_t>(library_.size()));
  out.f64(dt_);
  out.i64(steps_);
  // Configuration and box.
  for (std::size_t i = 0; i < n; ++i) {
    out.i32(config_.templateIds[i]);
    out.vec3(config_.positions[i]);
    out.quat(config_.orientations[i]);
  }
  out.vec3(config_.box.lower);
  out.vec3(config_.box.upper);
  // Per-body integrator state.
  writeVec3s(out, velocity_);
  writeVec3s(out, angularVelocity_);
  writeVec3s(out, angularMomentum_);
  writeVec3s(out, lastDisplacement_);
  writeVec3s(out, lastRotation_);
  writeDoubles(out, travel_);
  writeDoubles(out, travelAtRebuild_);
  writeVec3s(out, scaledMass_);
  writeDoubles(out, scaledInertia_);
  for (std::size_t i = 0; i < n; ++i) {
    for (int w = 0; w < 6; ++w) {
      out.vec3(wallHistory_[i][static_cast<std::size_t>(w)].shearForce);
      writeWallForce(out, wallOut_[i][static_cast<std::size_t>(w)]);
    }
  }
  // Pairs.
  out.tag("PAIR");
  out.u64(pairs_.size());
  for (const PairRecord& r : pairs_) {
    out.i32(r.body1);
    out.i32(r.body2);
    out.i32(r.gjk.count);
    for (int k = 0; k < 4; ++k) {
      out.i32(r.gjk.idA[static_cast<std::size_t>(k)]);
      out.i32(r.gjk.idB[static_cast<std::size_t>(k)]);
    }
    out.vec3(r.history.shearForce);
    out.vec3(r.history.rollingMoment);
    out.vec3(r.history.normal);
    out.f64(r.distance);
    out.f64(r.travel1);
    out.f64(r.travel2);
    out.boolean(r.known);
  }
  out.u64(pairOut_.size());
  for (const PairResult& r : pairOut_) {
    out.boolean(r.evaluated);
    out.boolean(r.interacting);
    out.boolean(r.contact);
    out.f64(r.theta);
    out.f64(r.distanceBound);
    out.f64(r.stiffness);
    out.f64(r.overlap);
    out.f64(r.forceMagnitude);
    out.vec3(r.force1);
    out.vec3(r.torque1);
    out.vec3(r.torque2);
  }
  writeInts(out, bodyPairStart_);
  writeInts(out, bodyPairs_);
  out.boolean(needRebuild_);
  // The last step's statistics and the kinetic-energy bookkeeping.
  out.tag("STAT");
  const StepStats& st = stats_;
  out.f64(st.meanForceRatio);
  out.f64(st.maxForceRatio);
  out.i32(st.maxRatioBody);
  out.f64(st.maxDisplacement);
  out.boolean(st.everyBodyInteracts);
  out.i32(st.isolatedBodies);
  out.f64(st.kineticEnergy);
  out.f64(st.inertiaRatio);
  out.f64(st.maxInertiaRatio);
  for (const double f : st.wallForce) out.f64(f);
  out.f64(st.topWallStiffness);
  out.f64(st.topWallClearance);
  out.f64(st.highestPoint);
  out.i32(st.candidatePairs);
  out.i32(st.evaluatedPairs);
  out.i32(st.interactingPairs);
  out.i32(st.contactPairs);
  out.boolean(st.rebuilt);
  out.f64(kineticEnergy_);
  out.f64(lastHalfKinetic_);
}

void Simulation::restoreState(checkpoint::ByteReader& in) {
  in.tag("SIM1");
  const std::size_t n = in.count(4 + 24 + 32);
  // The broad-phase tree gets every body's box at the next rebuildPairs() (see the header),
  // so its leaves only have to exist for no more bodies than there are now.
  if (tree_.size() > static_cast<int>(n)) in.fail("restored into a simulation with more platelets");
  const std::uint64_t templates = in.u64();
  if (templates != static_cast<std::uint64_t>(library_.size())) {
    in.fail("the checkpoint has " + std::to_string(templates) + " templates, the scenario " +
            std::to_string(library_.size()));
  }
  dt_ = in.f64();
  steps_ = in.i64();
  Configuration c;
  c.templateIds.resize(n);
  c.positions.resize(n);
  c.orientations.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    c.templateIds[i] = in.i32();
    if (c.templateIds[i] < 0 || c.templateIds[i] >= library_.size()) {
      in.fail("platelet " + std::to_string(i) + " has template " +
              std::to_string(c.templateIds[i]));
    }
    c.positions[i] = in.vec3();
    c.orientations[i] = in.quat();
  }
  c.box.lower = in.vec3();
  c.box.upper = in.vec3();
  config_ = std::move(c);
  velocity_ = readVec3s(in, n, "velocities");
  angularVelocity_ = readVec3s(in, n, "angular velocities");
  angularMomentum_ = readVec3s(in, n, "angular momenta");
  lastDisplacement_ = readVec3s(in, n, "last displacements");
  lastRotation_ = readVec3s(in, n, "last rotations");
  travel_ = readDoubles(in, n, "travel counters");
  travelAtRebuild_ = readDoubles(in, n, "travel counters at the last rebuild");
  scaledMass_ = readVec3s(in, n, "scaled masses");
  scaledInertia_ = readDoubles(in, n, "scaled inertias");
  wallHistory_.assign(n, {});
  wallOut_.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    for (int w = 0; w < 6; ++w) {
      wallHistory_[i][static_cast<std::size_t>(w)].shearForce = in.vec3();
      wallOut_[i][static_cast<std::size_t>(w)] = readWallForce(in);
    }
  }

  in.tag("PAIR");
  const int bodies = static_cast<int>(n);
  pairs_.assign(in.count(8 + 4 + 32 + 72 + 25), PairRecord{});
  for (PairRecord& r : pairs_) {
    r.body1 = in.i32();
    r.body2 = in.i32();
    if (r.body1 < 0 || r.body2 <= r.body1 || r.body2 >= bodies) {
      in.fail("a pair record (" + std::to_string(r.body1) + ", " + std::to_string(r.body2) +
              ") does not fit " + std::to_string(n) + " platelets");
    }
    r.gjk.count = in.i32();
    for (int k = 0; k < 4; ++k) {
      r.gjk.idA[static_cast<std::size_t>(k)] = static_cast<std::int16_t>(in.i32());
      r.gjk.idB[static_cast<std::size_t>(k)] = static_cast<std::int16_t>(in.i32());
    }
    r.history.shearForce = in.vec3();
    r.history.rollingMoment = in.vec3();
    r.history.normal = in.vec3();
    r.distance = in.f64();
    r.travel1 = in.f64();
    r.travel2 = in.f64();
    r.known = in.boolean();
  }
  pairOut_.assign(in.count(3 + 40 + 72), PairResult{});
  if (pairOut_.size() != pairs_.size()) in.fail("pair results do not match the pair records");
  for (PairResult& r : pairOut_) {
    r.evaluated = in.boolean();
    r.interacting = in.boolean();
    r.contact = in.boolean();
    r.theta = in.f64();
    r.distanceBound = in.f64();
    r.stiffness = in.f64();
    r.overlap = in.f64();
    r.forceMagnitude = in.f64();
    r.force1 = in.vec3();
    r.torque1 = in.vec3();
    r.torque2 = in.vec3();
  }
  bodyPairStart_ = readInts(in);
  bodyPairs_ = readInts(in);
  needRebuild_ = in.boolean();
  // The CSR lists must index the pairs (unless a rebuild replaces them before any use).
  if (!needRebuild_) {
    if (bodyPairStart_.size() != n + 1 || bodyPairStart_.front() != 0 ||
        bodyPairStart_.back() != static_cast<int>(bodyPairs_.size()) ||
        bodyPairs_.size() != 2 * pairs_.size()) {
      in.fail("the per-body pair lists do not match the pair records");
    }
    for (const int entry : bodyPairs_) {
      if (entry < 0 || static_cast<std::size_t>(entry >> 1) >= pairs_.size())
        in.fail("a per-body pair list entry is out of range");
    }
  }

  in.tag("STAT");
  StepStats& st = stats_;
  st = StepStats{};
  st.meanForceRatio = in.f64();
  st.maxForceRatio = in.f64();
  st.maxRatioBody = in.i32();
  st.maxDisplacement = in.f64();
  st.everyBodyInteracts = in.boolean();
  st.isolatedBodies = in.i32();
  st.kineticEnergy = in.f64();
  st.inertiaRatio = in.f64();
  st.maxInertiaRatio = in.f64();
  for (double& f : st.wallForce) f = in.f64();
  st.topWallStiffness = in.f64();
  st.topWallClearance = in.f64();
  st.highestPoint = in.f64();
  st.candidatePairs = in.i32();
  st.evaluatedPairs = in.i32();
  st.interactingPairs = in.i32();
  st.contactPairs = in.i32();
  st.rebuilt = in.boolean();
  kineticEnergy_ = in.f64();
  lastHalfKinetic_ = in.f64();
  // The broad-phase tree gets every body's box at the next rebuildPairs() (see the header),
  // so its leaves only have to exist for no more bodies than there are now.
}

}  // namespace claydem::engine
