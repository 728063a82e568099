// The platelets' contacts with the walls, stored only where a wall is within reach.
//
// A body's contact with wall w is evaluated only when the wall lies within `reach` of its
// bounding sphere (engine/core/walls.hpp). Beyond it the contact is known to be open and the
// sphere gives a lower bound on the gap; its shear history is cleared. Most platelets of a bed
// are far from every wall (in a tiled or periodic bed nearly all of them), so the output
// (176 bytes) and the shear history (24 bytes) are kept only for the (body, wall) pairs within
// reach, in body order and in `Wall` order within a body: six of each per platelet was a
// fifth of the memory of a 128,000-platelet bed (docs/PERFORMANCE.md). Every body keeps its
// six gaps: exact within reach, the lower bound beyond.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/assembly/configuration.hpp"
#include "engine/core/platelet_library.hpp"
#include "engine/core/walls.hpp"
#include "physics/laws/wall_contact.hpp"

namespace claydem::engine {

class WallContacts {
 public:
  // `bodies` platelets, each far from every wall (gaps infinite) until the first plan.
  void reset(std::size_t bodies);
  std::size_t size() const { return mask_.size(); }

  // Decides this step's entries from the bodies' centroids: wall w is within reach of body i
  // when its distance to the centroid, less the template's bounding radius, is at most `reach`
  // (the side walls of a periodic box never are). Entries that stay within reach keep their
  // shear history; new ones start without; outputs are reset to "no contact" with the gap's
  // lower bound until evaluated. OpenMP over bodies around one serial prefix sum.
  void plan(const Box& box, const std::vector<Vec3>& centroids, const std::vector<int>& templateIds,
            const PlateletLibrary& library, double reach);

  bool near(std::size_t i, Wall w) const { return (mask_[i] >> wallIndex(w)) & 1u; }
  bool anyNear(std::size_t i) const { return mask_[i] != 0; }
  // Exact within reach, a lower bound beyond it [nm].
  double gap(std::size_t i, Wall w) const {
    return near(i, w) ? out_[entry(i, w)].gap : gap_[i][w];
  }
  bool contact(std::size_t i, Wall w) const {
    const physics::WallContactForce* f = find(i, w);
    return f != nullptr && f->contact;
  }
  // The evaluated contact, or null when the wall is beyond reach (no contact then).
  const physics::WallContactForce* find(std::size_t i, Wall w) const {
    return near(i, w) ? &out_[entry(i, w)] : nullptr;
  }
  // The contact as if stored for every wall: beyond reach, no contact at the gap's lower bound.
  physics::WallContactForce at(std::size_t i, Wall w) const;
  // Beyond reach, no shear force.
  physics::WallContactHistory history(std::size_t i, Wall w) const;

  // Calls f(wall, contact) for body i's walls within reach, in `Wall` order.
  template <class F>
  void forEachNear(std::size_t i, F&& f) const {
    for (const Wall w : kWalls)
      if (near(i, w)) f(w, out_[entry(i, w)]);
  }

  // For the wall stage of a step (walls.hpp): body i's entry for wall w, which must be within
  // reach (its gap is the output's). Different bodies may be written from different threads.
  physics::WallContactForce& outputEntry(std::size_t i, Wall w) { return out_[entry(i, w)]; }
  physics::WallContactHistory& historyEntry(std::size_t i, Wall w) { return history_[entry(i, w)]; }

  // A checkpoint's dense record (all six walls of every body): every entry within reach until
  // the next plan, so that each output and history reads back exactly as written.
  void restore(const std::vector<PerWall<physics::WallContactHistory>>& histories,
               const std::vector<PerWall<physics::WallContactForce>>& outputs);

 private:
  std::size_t entry(std::size_t i, Wall w) const {
    const unsigned below = mask_[i] & ((1u << wallIndex(w)) - 1u);
    return static_cast<std::size_t>(first_[i]) +
           static_cast<std::size_t>(__builtin_popcount(below));
  }

  std::vector<std::uint8_t> mask_;    // per body: bit w set when wall w is within reach
  std::vector<std::uint32_t> first_;  // per body: its first entry (CSR, size bodies + 1)
  std::vector<PerWall<double>> gap_;  // per body: the lower bound beyond reach [nm]
  std::vector<physics::WallContactForce> out_;
  std::vector<physics::WallContactHistory> history_;
  // The plan's scratch: the new layout before it replaces the old one.
  std::vector<std::uint8_t> nextMask_;
  std::vector<std::uint32_t> nextFirst_;
  std::vector<physics::WallContactHistory> nextHistory_;
};

}  // namespace claydem::engine
