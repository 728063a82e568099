#include "engine/core/clusters.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace claydem::engine {
namespace {

// Union-find whose root is always the smallest index of its set, so that labels do not
// depend on the order in which links are added.
int findRoot(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    int& up = parent[static_cast<std::size_t>(x)];
    up = parent[static_cast<std::size_t>(up)];  // path halving
    x = up;
  }
  return x;
}

void link(std::vector<int>& parent, int a, int b) {
  const int ra = findRoot(parent, a);
  const int rb = findRoot(parent, b);
  if (ra < rb) parent[static_cast<std::size_t>(rb)] = ra;
  if (rb < ra) parent[static_cast<std::size_t>(ra)] = rb;
}

// How far a body may fall (along -z) before coming within d_m of another, as a clearance in
// the sense of the floor's gap (fall room = clearance - d_m). The distance between two convex
// bodies, as one translates along a line, is a convex function of the translation, so it lies
// above its tangent: after a fall t it is at least gap - rate t, rate = n . z the rate at which
// the fall closes it (n the unit normal from the other body towards the falling one). A
// neighbour beside or above a falling body (rate <= 0) does not limit its fall at all; one
// straight below limits it by the gap, as a floor does. Without the normal (only the bound is
// known) every direction counts.
double fallClearance(double gap, double rate, double mechanicalGap) {
  if (std::isnan(rate)) return gap;
  if (gap <= mechanicalGap) return gap;
  if (rate <= 1e-6) return std::numeric_limits<double>::infinity();
  return mechanicalGap + (gap - mechanicalGap) / std::min(rate, 1.0);
}

}  // namespace

void interactingLinks(const std::vector<PairRecord>& pairs, const std::vector<PairResult>& results,
                      Links& blocks) {
  const std::size_t count = pairs.size();
  const int threads = std::max(1, omp_get_max_threads());
  blocks.resize(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  {
    const std::size_t b = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t t = static_cast<std::size_t>(threads);
    std::vector<std::pair<int, int>>& mine = blocks[b];
    mine.clear();
    for (std::size_t k = count * b / t; k < count * (b + 1) / t; ++k)
      if (results[k].interacting) mine.emplace_back(pairs[k].body1, pairs[k].body2);
  }
}

void labelClusters(const Links& links, const WallContacts& wallOut,
                   const std::vector<int>& templateIds, const PlateletLibrary& library,
                   const std::vector<physics::WallContactParams>& wallContact, double mechanicalGap,
                   double wallReach, bool sideWallsCarry, Clusters& out) {
  const std::size_t bodies = templateIds.size();
  std::vector<int>& root = out.root;
  root.resize(bodies);
  for (std::size_t i = 0; i < bodies; ++i) root[i] = static_cast<int>(i);
  for (const std::vector<std::pair<int, int>>& block : links)
    for (const auto& [a, b] : block) link(root, a, b);
  for (std::size_t i = 0; i < bodies; ++i) root[i] = findRoot(root, static_cast<int>(i));

  // Per cluster (at its root): touching what carries, weight, lowest floor gap, softest
  // wall contact.
  const double inf = std::numeric_limits<double>::infinity();
  out.carried.assign(bodies, 0);
  out.weight.assign(bodies, 0.0);
  out.wallStiffness.assign(bodies, inf);
  std::vector<double>& weight = out.weight;
  std::vector<double>& stiffness = out.wallStiffness;
  std::vector<double> lowest(bodies, inf);
  for (std::size_t i = 0; i < bodies; ++i) {
    const std::size_t r = static_cast<std::size_t>(root[i]);
    bool carries = wallOut.contact(i, Wall::Floor);
    if (sideWallsCarry)
      for (const Wall w : {Wall::XMin, Wall::XMax, Wall::YMin, Wall::YMax})
        carries = carries || wallOut.contact(i, w);
    if (carries) out.carried[r] = 1;
    const int t = templateIds[i];
    weight[r] += library[t].weight;
    lowest[r] = std::min(lowest[r], wallOut.gap(i, Wall::Floor));
    stiffness[r] = std::min(stiffness[r], wallContact[static_cast<std::size_t>(t)].normalStiffness);
  }
  for (std::size_t r = 0; r < bodies; ++r)
    if (root[r] == static_cast<int>(r) && lowest[r] <= wallReach &&
        lowest[r] < mechanicalGap + weight[r] / stiffness[r])
      out.carried[r] = 1;
  out.floating = 0;
  out.floatingBodies = 0;
  for (std::size_t i = 0; i < bodies; ++i) {
    if (out.carried[static_cast<std::size_t>(root[i])]) continue;
    ++out.floatingBodies;
    if (root[i] == static_cast<int>(i)) ++out.floating;
  }
}

void fallFloatingClusters(const Clusters& clusters, const ClusterFallInput& in,
                          std::vector<Vec3>& positions, BodyMotion& motion,
                          std::vector<double>& stepLength) {
  if (clusters.floating == 0) return;
  const std::size_t n = positions.size();
  const double inf = std::numeric_limits<double>::infinity();
  // Per cluster (at its root): clearance to anything outside it after the step just taken,
  // the softest contact it could land on, and the longest step its platelets took.
  std::vector<double> clearance(n, inf), stepped(n, 0.0);
  std::vector<double> stiffness = clusters.wallStiffness;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(clusters.root[i]);
    if (clusters.carried[r]) continue;
    stepped[r] = std::max(stepped[r], in.stepLength[i]);
    // What the step just taken can have closed of the floor's gap: no point drops by more than
    // the centroid's drop plus |dtheta| R_b (|(R - I) r| <= |dtheta| |r|). The whole step
    // length instead held a platelet drifting sideways above the floor for good.
    const double radius = in.library[in.templateIds[i]].boundingRadius;
    const double drop =
        std::max(-motion.lastDisplacement[i].z(), 0.0) + motion.lastRotation[i].norm() * radius;
    clearance[r] = std::min(clearance[r], in.wallOut.gap(i, Wall::Floor) - drop);
  }
  for (std::size_t k = 0; k < in.pairs.size(); ++k) {
    const std::size_t a = static_cast<std::size_t>(in.pairs[k].body1);
    const std::size_t b = static_cast<std::size_t>(in.pairs[k].body2);
    const std::size_t ra = static_cast<std::size_t>(clusters.root[a]);
    const std::size_t rb = static_cast<std::size_t>(clusters.root[b]);
    if (ra == rb) continue;
    const double gap = in.results[k].distanceBound - in.stepLength[a] - in.stepLength[b];
    const double nz = in.results[k].normalZ;
    if (!clusters.carried[ra])
      clearance[ra] = std::min(clearance[ra], fallClearance(gap, nz, in.mechanicalGap));
    if (!clusters.carried[rb])
      clearance[rb] = std::min(clearance[rb], fallClearance(gap, -nz, in.mechanicalGap));
    // A contact with a platelet of another cluster is as stiff as the pair's contact.
    const double kn = in.library.pairContact(in.templateIds[a], in.templateIds[b]).normalStiffness;
    if (!clusters.carried[ra]) stiffness[ra] = std::min(stiffness[ra], kn);
    if (!clusters.carried[rb]) stiffness[rb] = std::min(stiffness[rb], kn);
  }
  // The fall of each floating cluster: half its clearance beyond d_m, plus the overlap that
  // carries its weight, within what the free step leaves after the step just taken.
  std::vector<double> fall(n, 0.0);
  for (std::size_t r = 0; r < n; ++r) {
    if (clusters.root[r] != static_cast<int>(r) || clusters.carried[r]) continue;
    const double room =
        0.5 * std::max(clearance[r] - in.mechanicalGap, 0.0) + clusters.weight[r] / stiffness[r];
    fall[r] = std::clamp(std::min(room, in.freeStep - stepped[r]), 0.0, in.freeStep);
  }
  // A lone floating platelet feels nothing but its weight, and its fall is its motion: a
  // velocity left over from the relaxation cannot be damped (local damping scales with |F|) and
  // is removed, with its spin. Measured on the quick scenario before: lone platelets within
  // reach of a neighbour they did not interact with, made heavy by the contact about to form,
  // coasted at a constant velocity for 15,000 steps, some upwards against their weight, and
  // hovered above the floor while the fall kept halving their clearance. In a cluster of
  // several the velocities are the relaxation's motions inside it and are kept (removing the
  // cluster's mean velocity gave the platelet under a tipping one an upward velocity, and the
  // pair of SimulationWeight's rim case never settled).
  std::vector<int> members(n, 0);
  for (std::size_t i = 0; i < n; ++i) ++members[static_cast<std::size_t>(clusters.root[i])];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(clusters.root[i]);
    if (clusters.carried[r] || members[r] != 1) continue;
    motion.velocity[i].setZero();
    motion.angularVelocity[i].setZero();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double dz = fall[static_cast<std::size_t>(clusters.root[i])];
    if (!(dz > 0)) continue;
    positions[i].z() -= dz;
    motion.lastDisplacement[i].z() -= dz;
    motion.travel[i] += dz;
    stepLength[i] += dz;
  }
}

}  // namespace claydem::engine
