#include "engine/core/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace claydem::engine {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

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
  config_.box.periodic = params_.walls && params_.periodic;
  if (n > 0) checkPeriodicCell();  // (an empty configuration is one to restore a checkpoint into)
  for (Vec3& x : config_.positions) config_.box.wrap(x);
  motion_.resize(n, usesPatches());
  boxes_.resize(n);
  loads_.resize(n);
  report_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    motion_.scaledMass[i] = Vec3::Constant(library_[config_.templateIds[i]].mass);
    motion_.scaledInertia[i] = library_[config_.templateIds[i]].maxInertia;
  }
  walls_.reset(n);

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

void Simulation::checkPeriodicCell() const {
  if (!config_.box.periodic) return;
  // Each pair is evaluated with one image of its second body, the one nearest the first
  // (Box::minimumImage of the centroids): the only one within reach in a cell this wide.
  double largestRadius = 0;
  for (int t = 0; t < library_.size(); ++t)
    largestRadius = std::max(largestRadius, library_[t].boundingRadius);
  const double needed =
      periodicMinimumWidth(largestRadius, params_.interaction.cutoff, params_.integrator.skin);
  const Vec3 size = config_.box.size();
  if (std::min(size.x(), size.y()) > needed) return;
  std::ostringstream msg;
  msg << "box.lateral: periodic needs a box wider than 4 R_b + 2 cut-off + 4 skin = " << needed
      << " nm (R_b " << largestRadius << " nm, the largest bounding radius), got " << size.x()
      << " x " << size.y() << " nm";
  throw std::invalid_argument(msg.str());
}

bool Simulation::usesPatches() const {
  const Relaxation relaxation = params_.integrator.relaxation;
  return params_.integrator.mode == IntegratorMode::QuasiStatic &&
         (relaxation == Relaxation::Block || relaxation == Relaxation::Fire);
}

void Simulation::setAngularVelocity(std::size_t body, const Vec3& omega) {
  motion_.angularVelocity[body] = omega;
  const Mat3 r = config_.orientations[body].toRotationMatrix();
  motion_.angularMomentum[body] =
      r * library_[config_.templateIds[body]].inertia * r.transpose() * omega;
}

double Simulation::movedSinceBox(std::size_t i) const {
  // Any point p of the body: x - x0 = (c - c0) + (R - R0) p_b, and |(R - R0) p_b| =
  // |(R R0^T - I) R0 p_b| <= 2 sin(phi/2) R_b, phi the angle of R R0^T, sin(phi/2) the
  // vector part's length of q q0^* (either sign of q).
  const Quat turn = config_.orientations[i] * motion_.boxOrientation[i].conjugate();
  return (config_.positions[i] - motion_.boxPosition[i]).norm() +
         2.0 * turn.vec().norm() * library_[config_.templateIds[i]].boundingRadius;
}

geometry::Aabb Simulation::boxAt(std::size_t i) const {
  const double margin = 0.5 * (params_.interaction.cutoff + params_.integrator.skin);
  const geometry::Prism& prism = *library_[config_.templateIds[i]].prism;
  Pose pose;
  pose.position = motion_.boxPosition[i];
  pose.orientation = motion_.boxOrientation[i];
  return geometry::boundingBox(prism.vertices(), pose, margin);
}

void Simulation::findRefits() {
  const std::size_t n = config_.size();
  refit_.clear();
  if (needRebuild_) {
    for (std::size_t i = 0; i < n; ++i) refit_.push_back(static_cast<int>(i));
    return;
  }
  const double limit = 0.5 * params_.integrator.skin;
  movedFlag_.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < static_cast<long long>(n); ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    movedFlag_[i] = movedSinceBox(i) > limit ? 1 : 0;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (movedFlag_[i]) refit_.push_back(static_cast<int>(i));
}

void Simulation::refitBoxes() {
  const long long count = static_cast<long long>(refit_.size());
#pragma omp parallel for schedule(static)
  for (long long kk = 0; kk < count; ++kk) {
    const std::size_t i = static_cast<std::size_t>(refit_[static_cast<std::size_t>(kk)]);
    motion_.boxPosition[i] = config_.positions[i];
    motion_.boxOrientation[i] = config_.orientations[i];
    boxes_[i] = boxAt(i);
  }
}

namespace {

// Resizes v to `size`, with room for a sixteenth more when it must grow: a std::vector left
// to grow by itself doubles its capacity (120 bytes a pair of slack in the results), and one
// grown to the exact size is reallocated, and its fresh pages faulted in, on every step that
// adds a pair (a fifth of a 32,000-platelet step, 2026-12-24).
template <typename T>
void resizeWithHeadroom(std::vector<T>& v, std::size_t size) {
  if (size > v.capacity()) v.reserve(size + size / 16);
  v.resize(size);
}

using Clock = std::chrono::steady_clock;

// Seconds since `start` (the stage clocks of step()).
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

void Simulation::mergePairList(const std::vector<std::pair<int, int>>& candidates) {
  // Merge with the old records (both sorted by (i, j)): histories and caches survive.
  std::vector<PairRecord> merged;
  merged.reserve(candidates.size() + candidates.size() / 16);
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
}

void Simulation::editPairList(const std::vector<std::pair<int, int>>& before,
                              const std::vector<std::pair<int, int>>& after) {
  // The refitted bodies' pairs that went and came (both sorted); every other record stays.
  std::vector<std::pair<int, int>> gone, come;
  std::set_difference(before.begin(), before.end(), after.begin(), after.end(),
                      std::back_inserter(gone));
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                      std::back_inserter(come));
  const auto key = [](const PairRecord& r) { return std::make_pair(r.body1, r.body2); };
  // Removal: one stable compaction in place.
  if (!gone.empty()) {
    std::size_t write = 0, g = 0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      if (g < gone.size() && key(pairs_[k]) == gone[g]) {
        ++g;
        continue;
      }
      if (write != k) pairs_[write] = pairs_[k];
      ++write;
    }
    pairs_.resize(write);
  }
  // Insertion: grow, then merge from the back, so that no record is moved twice.
  if (!come.empty()) {
    const std::size_t old = pairs_.size();
    resizeWithHeadroom(pairs_, old + come.size());
    std::size_t read = old, add = come.size(), write = pairs_.size();
    while (add > 0) {
      --write;
      if (read > 0 && key(pairs_[read - 1]) > come[add - 1]) {
        pairs_[write] = pairs_[--read];
      } else {
        PairRecord r;
        r.body1 = come[add - 1].first;
        r.body2 = come[add - 1].second;
        pairs_[write] = r;
        --add;
      }
    }
  }
}

void Simulation::rebuildPairs() {
  const std::size_t n = config_.size();
  // The tree's updates in body order, from the boxes of refitBoxes().
  for (const int i : refit_) tree_.set(i, boxes_[static_cast<std::size_t>(i)]);

  // The candidates: every pair of intersecting boxes (periodic: of a box and another's
  // image). After a full rebuild from the tree's self-collision (periodic: every body's
  // query); otherwise the old pairs of bodies that kept their boxes, and each refitted
  // body's query (a pair of two refitted bodies found by the lower one's query), edited into
  // the list in place.
  const bool full = refit_.size() == n;
  if (!full || config_.box.periodic) {
    const Clock::time_point start = Clock::now();
    std::vector<std::vector<int>> hits(refit_.size());
    const long long count = static_cast<long long>(refit_.size());
#pragma omp parallel for schedule(dynamic, 4)
    for (long long kk = 0; kk < count; ++kk) {
      const std::size_t k = static_cast<std::size_t>(kk);
      overlappingImages(boxes_[static_cast<std::size_t>(refit_[k])], hits[k]);
    }
    stageSeconds_.lists += secondsSince(start);
    std::vector<std::pair<int, int>> found;
    for (std::size_t k = 0; k < refit_.size(); ++k) {
      const int i = refit_[k];
      for (const int j : hits[k]) {
        // A pair of two refitted bodies is found by the lower one's query.
        if (j == i || ((full || movedFlag_[static_cast<std::size_t>(j)]) && j < i)) continue;
        found.emplace_back(std::min(i, j), std::max(i, j));
      }
    }
    std::sort(found.begin(), found.end());
    if (full) {
      mergePairList(found);
      indexPairs();
      return;
    }
    // The refitted bodies' pairs as they were: the same set means the same list (the usual
    // case: a box moves on and still meets the same neighbours), and nothing is rebuilt.
    std::vector<std::pair<int, int>> before;
    for (const int i : refit_) {
      for (int e = bodyPairStart_[static_cast<std::size_t>(i)];
           e < bodyPairStart_[static_cast<std::size_t>(i) + 1]; ++e) {
        const PairRecord& r =
            pairs_[static_cast<std::size_t>(bodyPairs_[static_cast<std::size_t>(e)] >> 1)];
        const int other = r.body1 == i ? r.body2 : r.body1;
        if (movedFlag_[static_cast<std::size_t>(other)] && other < i) continue;
        before.emplace_back(r.body1, r.body2);
      }
    }
    std::sort(before.begin(), before.end());
    if (before == found) return;
    editPairList(before, found);
  } else {
    mergePairList(tree_.overlappingPairs());
  }
  indexPairs();
}

void Simulation::overlappingImages(const geometry::Aabb& box, std::vector<int>& out) const {
  tree_.overlapping(box, out);
  if (!config_.box.periodic) return;
  // The images of the other boxes, shifted by (sx Lx, sy Ly): those meeting `box` are the
  // boxes meeting `box` shifted the other way. Most of these queries end at the tree's root.
  thread_local std::vector<int> image;
  const Vec3 period = config_.box.size();
  for (int sx = -1; sx <= 1; ++sx) {
    for (int sy = -1; sy <= 1; ++sy) {
      if (sx == 0 && sy == 0) continue;
      const Vec3 shift(sx * period.x(), sy * period.y(), 0.0);
      tree_.overlapping(geometry::Aabb{box.lower - shift, box.upper - shift}, image);
      out.insert(out.end(), image.begin(), image.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void Simulation::indexPairs() {
  const Clock::time_point start = Clock::now();
  const std::size_t n = config_.size();
  // Every result is written by computePairs() before it is read: no initialisation needed.
  resizeWithHeadroom(pairOut_, pairs_.size());
  resizeWithHeadroom(pairBlock_, usesPatches() ? pairs_.size() : 0);

  // CSR lists: each body's pairs in increasing k. The pairs are cut into one block per
  // thread, in order; each block counts its bodies' entries, and then writes them after those
  // of the blocks before it, so the lists are the same for any number of threads. Reading the
  // records (136 bytes each for two ints) is what this costs: at 128,000 octagons it was
  // most of the serial share of a step (docs/PERFORMANCE.md).
  const std::size_t pairCount = pairs_.size();
  const int blocks = std::max(1, omp_get_max_threads());
  const std::size_t blockCount = static_cast<std::size_t>(blocks);
  blockSlots_.assign(blockCount * n, 0);
  bodyPairStart_.resize(n + 1);
  resizeWithHeadroom(bodyPairs_, 2 * pairCount);
#pragma omp parallel num_threads(blocks)
  {
    const std::size_t b = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t lo = pairCount * b / blockCount, hi = pairCount * (b + 1) / blockCount;
    int* slot = blockSlots_.data() + b * n;
    for (std::size_t k = lo; k < hi; ++k) {
      ++slot[pairs_[k].body1];
      ++slot[pairs_[k].body2];
    }
#pragma omp barrier
#pragma omp single
    {
      // Each block's first slot for each body (serial, O(bodies x blocks)).
      int total = 0;
      for (std::size_t i = 0; i < n; ++i) {
        bodyPairStart_[i] = total;
        for (std::size_t c = 0; c < blockCount; ++c) {
          int& entry = blockSlots_[c * n + i];
          const int count = entry;
          entry = total;
          total += count;
        }
      }
      bodyPairStart_[n] = total;
    }
    for (std::size_t k = lo; k < hi; ++k) {
      const PairRecord& r = pairs_[k];
      bodyPairs_[static_cast<std::size_t>(slot[r.body1]++)] = static_cast<int>(2 * k);
      bodyPairs_[static_cast<std::size_t>(slot[r.body2]++)] = static_cast<int>(2 * k + 1);
    }
  }
  needRebuild_ = false;
  stageSeconds_.lists += secondsSince(start);
}

void Simulation::computePairs() {
  const physics::InteractionParams& ip = params_.interaction;
  const std::vector<double>& travel = motion_.travel;
  const bool withPatch = usesPatches();
  const long long count = static_cast<long long>(pairs_.size());
  bool anyFailed = false;
  int evaluated = 0, interacting = 0, contacts = 0;  // integer sums: exact in any order
#pragma omp parallel for schedule(dynamic, 32) reduction(|| : anyFailed) \
    reduction(+ : evaluated, interacting, contacts)
  for (long long kk = 0; kk < count; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    PairRecord& rec = pairs_[k];
    PairResult& out = pairOut_[k];
    out = PairResult{};
    if (withPatch) pairBlock_[k] = PairBlockInput{};
    const std::size_t i = static_cast<std::size_t>(rec.body1);
    const std::size_t j = static_cast<std::size_t>(rec.body2);
    // No point of either body has moved by more than its travel since the last exact distance,
    // so the distance now lies within that distance +- both travels.
    bool overlapping = false;
    if (rec.known) {
      const double moved = (travel[i] - rec.travel1) + (travel[j] - rec.travel2);
      const double bound = rec.distance - moved;
      if (bound > ip.cutoff && bound > ip.mechanicalGap) {
        out.distanceBound = bound;  // certainly beyond the cut-off: no narrow phase
        continue;
      }
      overlapping = rec.distance + moved < 0;  // the prism GJK could only say "touching"
    }
    const PlateletTemplate& t1 = library_[config_.templateIds[i]];
    const PlateletTemplate& t2 = library_[config_.templateIds[j]];
    const Pose pose1 = config_.pose(i);
    Pose pose2 = config_.pose(j);
    // Periodic: body 2's image nearest body 1 (the constructor's width check makes it the only
    // one within reach); the pair is then evaluated exactly as one inside the cell.
    const Vec3 image2 = imageShift(pose1.position, pose2.position);
    pose2.position += image2;
    const geometry::ClosestPoints closest =
        overlapping ? geometry::prismOverlapPoints(*t1.hull, pose1, *t2.hull, pose2, &rec.gjk)
                    : geometry::prismClosestPoints(*t1.hull, pose1, *t2.hull, pose2, &rec.gjk);
    if (!closest.valid) {
      out.failed = true;
      anyFailed = true;
      continue;
    }
    rec.distance = closest.distance;
    rec.travel1 = travel[i];
    rec.travel2 = travel[j];
    rec.known = true;
    out.distanceBound = closest.distance;
    out.normalZ = static_cast<float>(closest.normal.z());
    if (closest.distance > ip.cutoff && closest.distance > ip.mechanicalGap) {
      rec.history = physics::ContactHistory{};
      continue;
    }
    physics::PairMotion motion;
    motion.displacement1 = motion_.lastDisplacement[i];
    motion.rotation1 = motion_.lastRotation[i];
    motion.displacement2 = motion_.lastDisplacement[j];
    motion.rotation2 = motion_.lastRotation[j];
    const physics::ContactParams& contact =
        library_.pairContact(config_.templateIds[i], config_.templateIds[j]);
    const physics::PairStepForces f =
        physics::evaluatePairStep({t1.prism, pose1}, {t2.prism, pose2}, closest, medium_, ip,
                                  contact, motion, rec.history, withPatch);
    out.evaluated = true;
    out.interacting = f.interacting;
    out.contact = f.contact;
    ++evaluated;
    interacting += f.interacting ? 1 : 0;
    contacts += f.contact ? 1 : 0;
    out.theta = f.theta;
    out.stiffness = f.stiffness;
    out.overlap = f.contact ? ip.mechanicalGap - closest.distance : 0.0;
    out.force1 = f.force1;
    out.torque1 = f.torque1;
    out.torque2 = f.torque2;
    // The force scale of the unbalanced-force ratio: every part counts, so a pair at rest
    // between repulsion and attraction is not mistaken for an unloaded one.
    out.forceMagnitude =
        f.doubleLayer.force.norm() + f.vanDerWaals.force.norm() + f.mechanical.force.norm();
    if (withPatch) {
      PairBlockInput& block = pairBlock_[k];
      block.pointOn1 = closest.pointOn1;
      block.pointOn2 = closest.pointOn2;
      block.normal = closest.normal;
      block.patch = f.patch;
      block.image2 = image2;
    }
  }
  pairCounts_ = {evaluated, interacting, contacts};
  if (!anyFailed) return;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (pairOut_[k].failed) {
      std::ostringstream msg;
      msg << "step " << steps_ << ": the distance between platelets " << pairs_[k].body1 << " and "
          << pairs_[k].body2 << " could not be computed (GJK/EPA failed)";
      throw std::runtime_error(msg.str());
    }
  }
}

void Simulation::gatherLoads() {
  const std::size_t n = config_.size();
  const physics::InteractionParams& ip = params_.interaction;
  const double dm = ip.mechanicalGap;
  // The capped relaxation counts contacts about to form: a pair whose gap beyond d_m is below
  // two in-contact steps, a wall closer than that (docs/engine.md).
  const double reachStep = params_.integrator.nearStepFraction * dm;
  if (params_.walls)
    walls_.plan(config_.box, config_.positions, config_.templateIds, library_, wallReach());

#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < static_cast<long long>(n); ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const int templateId = config_.templateIds[i];
    const PlateletTemplate& tmpl = library_[templateId];
    const Vec3 c = config_.positions[i];
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    double scale = 0, stiffness = 0, clearance = kInfinity, far = kInfinity;
    bool supported = false, inContact = false;

    // Pairs, in increasing pair index (a fixed order for any thread count).
    for (int e = bodyPairStart_[i]; e < bodyPairStart_[i + 1]; ++e) {
      const int entry = bodyPairs_[static_cast<std::size_t>(e)];
      const std::size_t k = static_cast<std::size_t>(entry >> 1);
      const PairResult& r = pairOut_[k];
      clearance = std::min(clearance, r.distanceBound);
      if (!r.evaluated) {
        far = std::min(far, r.distanceBound);
        continue;
      }
      if (entry & 1) {
        force -= r.force1;
        torque += r.torque2;
      } else {
        force += r.force1;
        torque += r.torque1;
      }
      stiffness += r.stiffness;
      if (!r.contact && r.distanceBound < dm + 2.0 * reachStep) {
        const PairRecord& rec = pairs_[k];
        stiffness += library_
                         .pairContact(config_.templateIds[static_cast<std::size_t>(rec.body1)],
                                      config_.templateIds[static_cast<std::size_t>(rec.body2)])
                         .normalStiffness;
      }
      scale += r.forceMagnitude;
      supported = supported || r.interacting;
      inContact = inContact || r.contact;
    }

    // Walls: mechanical contact from the penetrating vertices (SPEC 9).
    Vec3 wallStiffness = Vec3::Zero();
    if (params_.walls) {
      const physics::WallContactParams& wp = wallContact_[static_cast<std::size_t>(templateId)];
      if (walls_.anyNear(i)) {
        thread_local std::vector<Vec3> world;
        const Mat3 rot = config_.orientations[i].toRotationMatrix();
        const std::vector<Vec3>& body = tmpl.prism->vertices();
        world.resize(body.size());
        for (std::size_t v = 0; v < body.size(); ++v) world[v] = c + rot * body[v];
        const physics::BodyStep lastStep{c, motion_.lastDisplacement[i], motion_.lastRotation[i]};
        const BodyWallLoads walls =
            evaluateBodyWalls(config_.box, world, c, wp, lastStep, walls_, i);
        force += walls.force;
        torque += walls.torque;
        scale += walls.scale;
        supported = supported || walls.touching;
        inContact = inContact || walls.touching;
      }
      // Walls beyond reach are farther than 2 reachStep (wallReach()).
      walls_.forEachNear(i, [&](Wall w, const physics::WallContactForce& out) {
        if (!(out.contact || out.gap < 2.0 * reachStep)) return;
        // The normal spring along the wall's axis; with friction the shear spring along the
        // two axes in the wall's plane. Without it a platelet on a floor with friction kept its
        // true mass along the floor, under a 300 N/m shear spring (omega dt ~ 1e5), and slid
        // back and forth by the free step every step, the friction flipping sign (2026-12-18).
        const int axis = wallAxis(w);
        wallStiffness[axis] += wp.normalStiffness;
        if (wp.friction > 0)
          for (int a = 0; a < 3; ++a)
            if (a != axis) wallStiffness[a] += wp.shearStiffness;
      });
    }

    // Gravity with the buoyant density, along -z.
    force.z() -= tmpl.weight;
    scale += tmpl.weight;

    loads_.force[i] = force;
    loads_.torque[i] = torque;
    loads_.scale[i] = scale;
    loads_.supported[i] = supported ? 1 : 0;
    loads_.inContact[i] = inContact ? 1 : 0;
    loads_.clearance[i] = clearance;
    loads_.farClearance[i] = far;
    loads_.pairStiffness[i] = stiffness;
    loads_.wallStiffness[i] = wallStiffness;
  }
}

double Simulation::wallReach() const {
  // Walls are evaluated for a body within reach of touching in one step.
  const double dm = params_.interaction.mechanicalGap;
  return std::max(dm, 2.0 * params_.integrator.nearStepFraction * dm);
}

bool Simulation::clustersCarry() const { return params_.walls && params_.integrator.gravity > 0; }

void Simulation::markCarriedClusters() {
  // A platelet is supported when its cluster rests on the floor (or a side wall with
  // friction), not merely when a pair force acts on it: a floc in the water is falling.
  const Clock::time_point start = Clock::now();
  interactingLinks(pairs_, pairOut_, links_);
  stageSeconds_.lists += secondsSince(start);
  labelClusters(links_, walls_, config_.templateIds, library_, wallContact_,
                params_.interaction.mechanicalGap, wallReach(), params_.wallFriction > 0,
                clusters_);
  for (std::size_t i = 0; i < config_.size(); ++i)
    loads_.supported[i] = clusters_.carried[static_cast<std::size_t>(clusters_.root[i])];
}

void Simulation::moveBodies() {
  const StepView view{library_, params_,  wallContact_, config_.box,    dt_,        loads_,
                      pairs_,   pairOut_, pairBlock_,   bodyPairStart_, bodyPairs_, walls_};
  if (params_.integrator.mode == IntegratorMode::Dynamic) {
    integrateDynamic(view, config_, motion_, report_);
    return;
  }
  switch (params_.integrator.relaxation) {
    case Relaxation::Block:
      relaxBlock(view, config_, motion_, report_, nullptr);
      break;
    case Relaxation::Fire:
      relaxBlock(view, config_, motion_, report_, &fire_);
      break;
    case Relaxation::DensityScaling:
      relaxDensityScaling(view, config_, motion_, report_);
      break;
    case Relaxation::Capped:
      relaxCapped(view, config_, motion_, report_);
      break;
  }
}

void Simulation::reduceStatistics(double topWallStep) {
  const std::size_t n = config_.size();
  StepStats& st = stats_;
  st = StepStats{};
  st.topWallClearance = kInfinity;
  double sumNet = 0, sumScale = 0, sumMass = 0, worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const PlateletTemplate& tmpl = library_[config_.templateIds[i]];
    const double net = loads_.force[i].norm();
    const double unbalanced = std::max(net, loads_.torque[i].norm() / tmpl.boundingRadius);
    sumNet += net;
    sumScale += loads_.scale[i];
    if (unbalanced > worst) {
      worst = unbalanced;
      st.maxForceBody = static_cast<int>(i);
    }
    const double bodyRatio = loads_.scale[i] > 0 ? unbalanced / loads_.scale[i] : 0.0;
    if (bodyRatio > st.maxBodyRatio) {
      st.maxBodyRatio = bodyRatio;
      st.maxBodyRatioBody = static_cast<int>(i);
    }
    if (report_.displacement[i] > st.maxDisplacement) {
      st.maxDisplacement = report_.displacement[i];
      st.maxDisplacementBody = static_cast<int>(i);
    }
    if (!loads_.supported[i]) ++st.unsupportedBodies;
    st.kineticEnergy += report_.kinetic[i];
    sumMass += report_.massRatio[i];
    st.maxInertiaRatio = std::max(st.maxInertiaRatio, report_.massRatio[i]);
    if (params_.walls) {
      walls_.forEachNear(i, [&](Wall w, const physics::WallContactForce& out) {
        if (!out.contact) return;
        st.wallForce[w] += out.force.dot(wallPlane(config_.box, w).normal);
        if (w == Wall::Top)
          st.topWallStiffness +=
              wallContact_[static_cast<std::size_t>(config_.templateIds[i])].normalStiffness;
      });
      st.topWallClearance = std::min(st.topWallClearance, walls_.gap(i, Wall::Top));
    }
  }
  st.meanForceRatio = sumScale > 0 ? sumNet / sumScale : 0.0;
  const double meanScale = n > 0 ? sumScale / static_cast<double>(n) : 0.0;
  st.maxForceRatio = meanScale > 0 ? worst / meanScale : 0.0;
  st.inertiaRatio = n > 0 ? sumMass / static_cast<double>(n) : 1.0;
  kineticEnergy_ = st.kineticEnergy;
  st.evaluatedPairs = pairCounts_[0];
  st.interactingPairs = pairCounts_[1];
  st.contactPairs = pairCounts_[2];
  st.candidatePairs = static_cast<int>(pairs_.size());

  // The top wall moves after the forces of this step.
  config_.box.upper.z() += topWallStep;
}

void Simulation::step(double topWallStep) {
  StageSeconds& times = stageSeconds_;
  Clock::time_point mark = Clock::now();
  const auto lap = [&mark](double& into) {
    const Clock::time_point now = Clock::now();
    into += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  findRefits();
  const bool rebuilt = !refit_.empty();
  if (rebuilt) refitBoxes();
  lap(times.boxes);
  const double listsBefore = times.lists;
  if (rebuilt) {
    rebuildPairs();  // adds its parallel parts to times.lists
    ++times.rebuilds;
    times.refits += static_cast<long long>(refit_.size());
  }
  lap(times.rebuild);
  times.rebuild -= times.lists - listsBefore;
  computePairs();
  lap(times.pairs);
  gatherLoads();
  lap(times.loads);
  // Serial, O(interacting pairs + bodies), counted with the statistics; the gathering of the
  // interacting pairs is parallel, counted with the lists.
  const double linksBefore = times.lists;
  if (clustersCarry()) markCarriedClusters();
  lap(times.statistics);
  times.statistics -= times.lists - linksBefore;
  moveBodies();
  lap(times.motion);
  if (clustersCarry() && params_.integrator.mode == IntegratorMode::QuasiStatic &&
      params_.integrator.clusterFall)
    fallFloatingClusters(
        clusters_,
        {pairs_, pairOut_, walls_, config_.templateIds, library_, report_.displacement,
         params_.interaction.mechanicalGap, params_.integrator.freeStep},
        config_.positions, motion_, report_.displacement);
  lap(times.statistics);
  if (config_.box.periodic)
    for (Vec3& x : config_.positions) config_.box.wrap(x);
  lap(times.motion);
  reduceStatistics(topWallStep);
  stats_.rebuilt = rebuilt;
  ++steps_;
  lap(times.statistics);
  ++times.steps;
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
    const std::size_t a = static_cast<std::size_t>(s.body1);
    const std::size_t b = static_cast<std::size_t>(s.body2);
    // Periodic: the branch across the boundary, to the image the pair was evaluated with.
    s.branch = config_.box.minimumImage((config_.positions[a] - motion_.lastDisplacement[a]) -
                                        (config_.positions[b] - motion_.lastDisplacement[b]));
    out.push_back(s);
  }
  return out;
}

std::vector<WallSample> Simulation::wallSamples() const {
  std::vector<WallSample> out;
  if (!params_.walls) return out;
  for (std::size_t i = 0; i < config_.size(); ++i) {
    walls_.forEachNear(i, [&](Wall w, const physics::WallContactForce& f) {
      if (!f.contact) return;
      WallSample s;
      s.body = static_cast<int>(i);
      s.wall = wallIndex(w);
      s.force = f.force;
      s.point = f.point;
      // The centroid's image next to the contact point (a body that crossed a periodic
      // boundary in the step was wrapped after its forces were computed).
      s.centroid = f.point + config_.box.minimumImage(config_.positions[i] -
                                                      motion_.lastDisplacement[i] - f.point);
      out.push_back(s);
    });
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
    p += library_[config_.templateIds[i]].mass * motion_.velocity[i];
  }
  return p;
}

Vec3 Simulation::angularMomentum() const {
  Vec3 l = Vec3::Zero();
  for (std::size_t i = 0; i < config_.size(); ++i) {
    const double m = library_[config_.templateIds[i]].mass;
    // Leapfrog: x^{n+1} = x^n + v^{n+1/2} dt; the conserved combination pairs x^n with
    // v^{n+1/2}, i.e. the position before the last drift.
    const Vec3 x = config_.positions[i] - motion_.lastDisplacement[i];
    l += x.cross(m * motion_.velocity[i]) + motion_.angularMomentum[i];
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

}  // namespace claydem::engine
