#include "engine/core/wall_contacts.hpp"

#include <array>
#include <limits>
#include <stdexcept>

namespace claydem::engine {

void WallContacts::reset(std::size_t bodies) {
  mask_.assign(bodies, 0);
  first_.assign(bodies + 1, 0);
  PerWall<double> far;
  far.values.fill(std::numeric_limits<double>::infinity());
  gap_.assign(bodies, far);
  out_.clear();
  history_.clear();
}

void WallContacts::plan(const Box& box, const std::vector<Vec3>& centroids,
                        const std::vector<int>& templateIds, const PlateletLibrary& library,
                        double reach) {
  const std::size_t n = mask_.size();
  std::array<physics::WallPlane, kWallCount> planes;
  for (const Wall w : kWalls) planes[static_cast<std::size_t>(wallIndex(w))] = wallPlane(box, w);
  nextMask_.resize(n);
  nextFirst_.resize(n + 1);

  // Which walls each body can reach, and the lower bound on the gap to the others.
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < static_cast<long long>(n); ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const double radius = library[templateIds[i]].boundingRadius;
    std::uint8_t mask = 0;
    for (const Wall w : kWalls) {
      const double bound =
          wallExists(box, w)
              ? planes[static_cast<std::size_t>(wallIndex(w))].distance(centroids[i]) - radius
              : std::numeric_limits<double>::infinity();
      gap_[i][w] = bound;
      if (bound <= reach) mask = static_cast<std::uint8_t>(mask | (1u << wallIndex(w)));
    }
    nextMask_[i] = mask;
  }

  std::size_t entries = 0;
  for (std::size_t i = 0; i < n; ++i) {
    nextFirst_[i] = static_cast<std::uint32_t>(entries);
    entries += static_cast<std::size_t>(__builtin_popcount(nextMask_[i]));
  }
  if (entries > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("WallContacts: more wall entries than 32-bit offsets hold");
  nextFirst_[n] = static_cast<std::uint32_t>(entries);
  // Grown with 1/16 headroom: the count changes a little from step to step.
  if (entries > nextHistory_.capacity()) nextHistory_.reserve(entries + entries / 16);
  if (entries > out_.capacity()) out_.reserve(entries + entries / 16);
  nextHistory_.resize(entries);
  out_.resize(entries);

  // The histories of entries that stay within reach move to their new places.
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < static_cast<long long>(n); ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    std::size_t next = nextFirst_[i];
    for (const Wall w : kWalls) {
      if (!((nextMask_[i] >> wallIndex(w)) & 1u)) continue;
      nextHistory_[next] = near(i, w) ? history_[entry(i, w)] : physics::WallContactHistory{};
      physics::WallContactForce& f = out_[next];
      f = physics::WallContactForce{};
      f.gap = gap_[i][w];
      ++next;
    }
  }
  mask_.swap(nextMask_);
  first_.swap(nextFirst_);
  history_.swap(nextHistory_);
}

physics::WallContactForce WallContacts::at(std::size_t i, Wall w) const {
  if (near(i, w)) return out_[entry(i, w)];
  physics::WallContactForce f;
  f.gap = gap_[i][w];
  return f;
}

physics::WallContactHistory WallContacts::history(std::size_t i, Wall w) const {
  return near(i, w) ? history_[entry(i, w)] : physics::WallContactHistory{};
}

void WallContacts::restore(const std::vector<PerWall<physics::WallContactHistory>>& histories,
                           const std::vector<PerWall<physics::WallContactForce>>& outputs) {
  const std::size_t n = outputs.size();
  mask_.assign(n, static_cast<std::uint8_t>((1u << kWallCount) - 1u));
  first_.resize(n + 1);
  gap_.resize(n);
  out_.resize(n * kWallCount);
  history_.resize(n * kWallCount);
  for (std::size_t i = 0; i < n; ++i) {
    first_[i] = static_cast<std::uint32_t>(i * kWallCount);
    for (const Wall w : kWalls) {
      out_[entry(i, w)] = outputs[i][w];
      history_[entry(i, w)] = histories[i][w];
      gap_[i][w] = outputs[i][w].gap;
    }
  }
  first_[n] = static_cast<std::uint32_t>(n * kWallCount);
}

}  // namespace claydem::engine
