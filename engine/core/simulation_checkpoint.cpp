// Checkpoints of a Simulation (docs/checkpoints.md): every array that the next step reads,
// doubles as their exact bits, so that a restored simulation continues bit for bit.
#include <string>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/core/simulation.hpp"

namespace claydem::engine {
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

void writeMat3(checkpoint::ByteWriter& out, const Mat3& m) {
  for (int k = 0; k < 9; ++k) out.f64(m.data()[k]);
}

Mat3 readMat3(checkpoint::ByteReader& in) {
  Mat3 m;
  for (int k = 0; k < 9; ++k) m.data()[k] = in.f64();
  return m;
}

void writeWallForce(checkpoint::ByteWriter& out, const physics::WallContactForce& f) {
  out.boolean(f.contact);
  out.vec3(f.force);
  out.vec3(f.point);
  out.f64(f.overlap);
  out.f64(f.gap);
  writeMat3(out, f.spread);
  out.vec3(f.deepest);
  out.boolean(f.sliding);
}

void writePatch(checkpoint::ByteWriter& out, const physics::StiffnessPatch& p) {
  out.vec3(p.point);
  out.vec3(p.direction);
  writeMat3(out, p.spread);
  out.f64(p.normal);
  out.vec3(p.shearPoint);
  out.f64(p.shear);
  out.vec3(p.slip);
  out.f64(p.geometric);
  out.f64(p.rolling);
}

physics::StiffnessPatch readPatch(checkpoint::ByteReader& in) {
  physics::StiffnessPatch p;
  p.point = in.vec3();
  p.direction = in.vec3();
  p.spread = readMat3(in);
  p.normal = in.f64();
  p.shearPoint = in.vec3();
  p.shear = in.f64();
  p.slip = in.vec3();
  p.geometric = in.f64();
  p.rolling = in.f64();
  return p;
}

physics::WallContactForce readWallForce(checkpoint::ByteReader& in) {
  physics::WallContactForce f;
  f.contact = in.boolean();
  f.force = in.vec3();
  f.point = in.vec3();
  f.overlap = in.f64();
  f.gap = in.f64();
  f.spread = readMat3(in);
  f.deepest = in.vec3();
  f.sliding = in.boolean();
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
  writeVec3s(out, motion_.velocity);
  writeVec3s(out, motion_.angularVelocity);
  writeVec3s(out, motion_.angularMomentum);
  writeVec3s(out, motion_.lastDisplacement);
  writeVec3s(out, motion_.lastRotation);
  writeDoubles(out, motion_.travel);
  writeVec3s(out, motion_.boxPosition);
  for (const Quat& q : motion_.boxOrientation) out.quat(q);
  writeVec3s(out, motion_.scaledMass);
  writeDoubles(out, motion_.scaledInertia);
  // Relaxations without block masses write zeros (the format does not depend on it).
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 36; ++k)
      out.f64(motion_.blockMass.empty() ? 0.0 : motion_.blockMass[i].data()[k]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (const Wall w : kWalls) {
      out.vec3(walls_.history(i, w).shearForce);
      writeWallForce(out, walls_.at(i, w));
    }
  }
  out.f64(fire_.timeScale);
  out.f64(fire_.mixing);
  out.i64(fire_.positive);
  out.i64(fire_.negative);
  out.i64(fire_.steps);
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
  const PairBlockInput noBlock{};
  for (std::size_t k = 0; k < pairOut_.size(); ++k) {
    const PairResult& r = pairOut_[k];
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
    // Relaxations without them write the defaults (the format does not depend on it).
    const PairBlockInput& block = pairBlock_.empty() ? noBlock : pairBlock_[k];
    out.vec3(block.pointOn1);
    out.vec3(block.pointOn2);
    out.vec3(block.normal);
    writePatch(out, block.patch);
  }
  writeInts(out, bodyPairStart_);
  writeInts(out, bodyPairs_);
  out.boolean(needRebuild_);
  // The last step's statistics and the kinetic-energy bookkeeping.
  out.tag("STAT");
  const StepStats& st = stats_;
  out.f64(st.meanForceRatio);
  out.f64(st.maxForceRatio);
  out.i32(st.maxForceBody);
  out.f64(st.maxBodyRatio);
  out.i32(st.maxBodyRatioBody);
  out.f64(st.maxDisplacement);
  out.i32(st.maxDisplacementBody);
  out.i32(st.unsupportedBodies);
  out.f64(st.kineticEnergy);
  out.f64(st.inertiaRatio);
  out.f64(st.maxInertiaRatio);
  for (const double f : st.wallForce.values) out.f64(f);
  out.f64(st.topWallStiffness);
  out.f64(st.topWallClearance);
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
  c.box.periodic = params_.walls && params_.periodic;  // from the scenario, not the payload
  config_ = std::move(c);
  if (n > 0) checkPeriodicCell();
  motion_.velocity = readVec3s(in, n, "velocities");
  motion_.angularVelocity = readVec3s(in, n, "angular velocities");
  motion_.angularMomentum = readVec3s(in, n, "angular momenta");
  motion_.lastDisplacement = readVec3s(in, n, "last displacements");
  motion_.lastRotation = readVec3s(in, n, "last rotations");
  motion_.travel = readDoubles(in, n, "travel counters");
  motion_.boxPosition = readVec3s(in, n, "positions of the broad-phase boxes");
  motion_.boxOrientation.assign(n, Quat::Identity());
  for (Quat& q : motion_.boxOrientation) q = in.quat();
  motion_.scaledMass = readVec3s(in, n, "scaled masses");
  motion_.scaledInertia = readDoubles(in, n, "scaled inertias");
  motion_.blockMass.assign(usesPatches() ? n : 0, Mat6::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 36; ++k) {
      const double value = in.f64();
      if (!motion_.blockMass.empty()) motion_.blockMass[i].data()[k] = value;
    }
  }
  {
    std::vector<PerWall<physics::WallContactHistory>> histories(n);
    std::vector<PerWall<physics::WallContactForce>> outputs(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (const Wall w : kWalls) {
        histories[i][w].shearForce = in.vec3();
        outputs[i][w] = readWallForce(in);
      }
    }
    walls_.restore(histories, outputs);
  }
  fire_.timeScale = in.f64();
  fire_.mixing = in.f64();
  fire_.positive = in.i64();
  fire_.negative = in.i64();
  fire_.steps = in.i64();
  loads_.resize(n);
  report_.resize(n);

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
  pairOut_.assign(in.count(3 + 40 + 72 + 72 + 144), PairResult{});
  if (pairOut_.size() != pairs_.size()) in.fail("pair results do not match the pair records");
  pairBlock_.assign(usesPatches() ? pairOut_.size() : 0, PairBlockInput{});
  for (std::size_t k = 0; k < pairOut_.size(); ++k) {
    PairResult& r = pairOut_[k];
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
    PairBlockInput block;
    block.pointOn1 = in.vec3();
    block.pointOn2 = in.vec3();
    block.normal = in.vec3();
    block.patch = readPatch(in);
    if (!pairBlock_.empty()) pairBlock_[k] = block;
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
  st.maxForceBody = in.i32();
  st.maxBodyRatio = in.f64();
  st.maxBodyRatioBody = in.i32();
  st.maxDisplacement = in.f64();
  st.maxDisplacementBody = in.i32();
  st.unsupportedBodies = in.i32();
  st.kineticEnergy = in.f64();
  st.inertiaRatio = in.f64();
  st.maxInertiaRatio = in.f64();
  for (double& f : st.wallForce.values) f = in.f64();
  st.topWallStiffness = in.f64();
  st.topWallClearance = in.f64();
  st.candidatePairs = in.i32();
  st.evaluatedPairs = in.i32();
  st.interactingPairs = in.i32();
  st.contactPairs = in.i32();
  st.rebuilt = in.boolean();
  kineticEnergy_ = in.f64();
  lastHalfKinetic_ = in.f64();
  // The broad-phase tree: every leaf at the box of its saved pose (after a full rebuild is
  // due, the next step sets them anyway).
  boxes_.resize(n);
  if (!needRebuild_) {
    for (std::size_t i = 0; i < n; ++i) {
      boxes_[i] = boxAt(i);
      tree_.set(static_cast<int>(i), boxes_[i]);
    }
  }
}

}  // namespace claydem::engine
