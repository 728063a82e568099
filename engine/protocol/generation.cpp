// Generation of the initial cloud (paper 2.5, SPEC 10) by random sequential insertion: each
// platelet in turn draws an orientation and a centroid until it lies at least minGap inside
// every wall and at least minGap from every platelet already placed (periodic lateral
// boundaries: from every periodic image of them, with walls only at the floor and the top).
//
// Generator: xoshiro256** (Blackman and Vigna, "Scrambled linear pseudorandom number
// generators", ACM TOMS 47 (2021), doi:10.1145/3460772), seeded with splitmix64 as its
// authors recommend. Orientations: Shoemake, "Uniform random rotations", Graphics Gems III
// (1992) 124-132, which is uniform (Haar) on SO(3).
//
// Draw order (fixed, so that a seed gives a bitwise identical cloud): first the templates of
// all platelets, then for each platelet, per attempt, one orientation (3 uniforms) and one
// centroid (3 uniforms), whether or not the orientation fits the box.
//
// Overlap search: a uniform grid of cells at least 2 r_max + minGap wide (r_max the largest
// bounding radius), so that every platelet close enough to matter has its centroid in one of
// the 27 cells around the candidate's. Rejected: testing every placed platelet (O(N^2) with
// N = 8000+). Each neighbour is first tested with bounding spheres and with the slabs
// |n . x| <= t/2 of both platelets against the other's bounding sphere; only pairs that
// pass both go to the exact, certified prism GJK.
#include "engine/protocol/generation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geometry/prism_distance.hpp"

namespace claydem::engine {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// A placed platelet, with what the cheap rejection tests need.
struct Placed {
  Pose pose;
  Vec3 normal;                // n = R e_z
  double boundingRadius = 0;  // [nm]
  double halfThickness = 0;   // [nm]
  const geometry::Prism* prism = nullptr;
};

// Uniform grid over the box: cell (ix, iy, iz) holds the indices of the placed platelets
// whose centroid lies in it, in placement order.
class Grid {
 public:
  // periodic: x and y wrap around (the cells next to the last are the first).
  Grid(const Vec3& size, double minCell, std::size_t maxCells, bool periodic)
      : periodic_(periodic) {
    for (int k = 0; k < 3; ++k) {
      n_[k] = std::max<long long>(1, static_cast<long long>(std::floor(size[k] / minCell)));
    }
    // Very tall or wide boxes (huge void ratio or lateral size): merge cells, which only
    // enlarges them, until the grid has no more than maxCells.
    while (static_cast<std::size_t>(n_[0] * n_[1] * n_[2]) > maxCells) {
      const int k = static_cast<int>(std::max_element(n_.begin(), n_.end()) - n_.begin());
      n_[k] = std::max<long long>(1, n_[k] / 2);
    }
    for (int k = 0; k < 3; ++k) inverseWidth_[k] = static_cast<double>(n_[k]) / size[k];
    cells_.resize(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]));
  }

  std::array<long long, 3> cellOf(const Vec3& x) const {
    std::array<long long, 3> c{};
    for (int k = 0; k < 3; ++k) {
      c[k] =
          std::clamp(static_cast<long long>(std::floor(x[k] * inverseWidth_[k])), 0LL, n_[k] - 1);
    }
    return c;
  }

  void insert(const Vec3& x, int index) {
    const auto c = cellOf(x);
    cells_[flat(c[0], c[1], c[2])].push_back(index);
  }

  // Calls visit(index) for every platelet in the 27 cells around x; stops at the first
  // visit returning false and returns false then.
  template <class F>
  bool forNeighbours(const Vec3& x, F&& visit) const {
    const auto c = cellOf(x);
    std::array<std::array<long long, 3>, 3> cells{};
    std::array<int, 3> count{};
    for (int k = 0; k < 3; ++k) {
      if (periodic_ && k < 2 && n_[k] < 3) {
        // Fewer than three cells around: every one is a neighbour, each visited once.
        for (long long i = 0; i < n_[k]; ++i) cells[k][static_cast<std::size_t>(count[k]++)] = i;
        continue;
      }
      for (long long i = c[k] - 1; i <= c[k] + 1; ++i) {
        long long cell = i;
        if (periodic_ && k < 2) cell = (i + n_[k]) % n_[k];
        if (cell < 0 || cell >= n_[k]) continue;
        cells[k][static_cast<std::size_t>(count[k]++)] = cell;
      }
    }
    for (int a = 0; a < count[2]; ++a) {
      for (int b = 0; b < count[1]; ++b) {
        for (int d = 0; d < count[0]; ++d) {
          for (int index : cells_[flat(cells[0][static_cast<std::size_t>(d)],
                                       cells[1][static_cast<std::size_t>(b)],
                                       cells[2][static_cast<std::size_t>(a)])]) {
            if (!visit(index)) return false;
          }
        }
      }
    }
    return true;
  }

 private:
  bool periodic_ = false;
  std::size_t flat(long long ix, long long iy, long long iz) const {
    return static_cast<std::size_t>((iz * n_[1] + iy) * n_[0] + ix);
  }
  std::array<long long, 3> n_{};
  Vec3 inverseWidth_ = Vec3::Zero();
  std::vector<std::vector<int>> cells_;
};

// True if the candidate is at least minGap from the placed platelet.
bool farEnough(const Placed& a, const Placed& b, double minGap) {
  const Vec3 offset = b.pose.position - a.pose.position;
  const double reach = a.boundingRadius + b.boundingRadius + minGap;
  if (offset.squaredNorm() > reach * reach) return true;
  // a lies in the slab |n_a . (x - c_a)| <= t_a / 2, b in its bounding sphere (and back).
  if (std::abs(a.normal.dot(offset)) - a.halfThickness - b.boundingRadius >= minGap) return true;
  if (std::abs(b.normal.dot(offset)) - b.halfThickness - a.boundingRadius >= minGap) return true;
  const geometry::PrismGjkResult gjk = geometry::prismGjk(*a.prism, a.pose, *b.prism, b.pose);
  return gjk.status == geometry::PrismGjkStatus::kSeparated && gjk.points.distance >= minGap;
}

// The same against every lateral image of b (b shifted by (sx Lx, sy Ly), |s| <= 1: with both
// centroids in the cell and a reach below the period, no other image can come within reach).
bool farEnoughPeriodic(const Placed& a, const Placed& b, double minGap, const Vec3& period) {
  for (int sx = -1; sx <= 1; ++sx) {
    for (int sy = -1; sy <= 1; ++sy) {
      Placed image = b;
      image.pose.position += Vec3(sx * period.x(), sy * period.y(), 0.0);
      if (!farEnough(a, image, minGap)) return false;
    }
  }
  return true;
}

std::string validate(const std::vector<geometry::Prism>& templates, const GenerationParams& p) {
  std::ostringstream out;
  if (templates.empty()) return "generation: the template list is empty";
  if (!p.templateWeights.empty()) {
    if (p.templateWeights.size() != templates.size())
      return "generation: " + std::to_string(p.templateWeights.size()) + " weights for " +
             std::to_string(templates.size()) + " templates";
    for (const double w : p.templateWeights)
      if (!(std::isfinite(w) && w > 0)) return "generation: template weights must be > 0";
  }
  if (p.count < 1)
    out << "generation: count must be >= 1, got " << p.count;
  else if (!(std::isfinite(p.voidRatio) && p.voidRatio > 0))
    out << "generation: void ratio must be finite and > 0, got " << p.voidRatio;
  else if (!(std::isfinite(p.lateralSize) && p.lateralSize >= 0))
    out << "generation: lateral size must be finite and >= 0 nm (0: automatic), got "
        << p.lateralSize;
  else if (!(std::isfinite(p.minGap) && p.minGap >= 0))
    out << "generation: minimum gap must be finite and >= 0 nm, got " << p.minGap;
  else if (p.maxAttemptsPerPlatelet < 1)
    out << "generation: attempts per platelet must be >= 1, got " << p.maxAttemptsPerPlatelet;
  return out.str();
}

}  // namespace

Random::Random(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& word : s_) word = splitmix64(x);
}

std::uint64_t Random::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Random::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

int Random::below(int n) {
  if (n < 1) throw std::invalid_argument("Random::below: n must be >= 1, got " + std::to_string(n));
  const auto range = static_cast<std::uint64_t>(n);
  // 2^64 mod n: the draws below it are the incomplete last block, rejected.
  const std::uint64_t threshold = (0 - range) % range;
  for (;;) {
    const std::uint64_t r = next();
    if (r >= threshold) return static_cast<int>(r % range);
  }
}

Quat Random::orientation() {
  const double u1 = uniform();
  const double u2 = uniform();
  const double u3 = uniform();
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  const double theta1 = 2.0 * std::numbers::pi * u2;
  const double theta2 = 2.0 * std::numbers::pi * u3;
  Quat q(a * std::sin(theta1), a * std::cos(theta1), b * std::sin(theta2),
         b * std::cos(theta2));  // (w, x, y, z)
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

double automaticLateralSize(const std::vector<geometry::Prism>& templates) {
  double largest = 0;
  for (const auto& prism : templates) {
    for (const Vec2& v : prism.polygon().vertices()) largest = std::max(largest, v.norm());
  }
  return 3.0 * 2.0 * largest;
}

Result<Configuration> generateAssembly(const std::vector<geometry::Prism>& templates,
                                       const GenerationParams& params) {
  if (std::string error = validate(templates, params); !error.empty()) {
    return Result<Configuration>::failure(std::move(error));
  }
  const int count = params.count;
  const double gap = params.minGap;
  Random random(params.seed);

  Configuration config;
  config.templateIds.resize(count);
  double solidVolume = 0;  // [nm^3]
  // Weighted draws: the first template whose cumulative weight exceeds u * total.
  std::vector<double> cumulative;
  for (const double w : params.templateWeights)
    cumulative.push_back((cumulative.empty() ? 0.0 : cumulative.back()) + w);
  for (int i = 0; i < count; ++i) {
    int id = 0;
    if (cumulative.empty()) {
      id = random.below(static_cast<int>(templates.size()));
    } else {
      const double u = random.uniform() * cumulative.back();
      while (id + 1 < static_cast<int>(cumulative.size()) && !(u < cumulative[id])) ++id;
    }
    config.templateIds[i] = id;
    solidVolume += templates[id].polygon().area() * templates[id].thickness();
  }
  const double lateral =
      params.lateralSize > 0 ? params.lateralSize : automaticLateralSize(templates);
  const double height = (1.0 + params.voidRatio) * solidVolume / (lateral * lateral);
  config.box.lower = Vec3::Zero();
  config.box.upper = Vec3(lateral, lateral, height);
  config.box.periodic = params.periodic;
  const Vec3 size = config.box.size();

  double largestRadius = 0;
  for (const auto& prism : templates)
    largestRadius = std::max(largestRadius, prism.boundingRadius());
  if (params.periodic && !(lateral > 2.0 * largestRadius + gap)) {
    std::ostringstream out;
    out << "generation: a periodic box must be wider than two bounding radii plus the minimum "
           "gap ("
        << 2.0 * largestRadius + gap << " nm), got " << lateral << " nm";
    return Result<Configuration>::failure(out.str());
  }
  Grid grid(size, 2.0 * largestRadius + gap, 8 * static_cast<std::size_t>(count) + 64,
            params.periodic);

  std::vector<Placed> placed;
  placed.reserve(count);
  config.positions.reserve(count);
  config.orientations.reserve(count);

  for (int i = 0; i < count; ++i) {
    const geometry::Prism& prism = templates[config.templateIds[i]];
    bool done = false;
    for (int attempt = 0; attempt < params.maxAttemptsPerPlatelet && !done; ++attempt) {
      const Quat q = random.orientation();
      Vec3 u;  // one statement per draw: argument evaluation order is unspecified
      for (int k = 0; k < 3; ++k) u[k] = random.uniform();

      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
      Vec3 hi = -lo;
      for (const Vec3& v : prism.vertices()) {
        const Vec3 r = q * v;
        lo = lo.cwiseMin(r);
        hi = hi.cwiseMax(r);
      }
      // Centroid range keeping every vertex at least gap inside the walls (periodic: the
      // floor and the top only; x and y anywhere in the cell).
      Vec3 from = Vec3::Constant(gap) - lo;
      Vec3 to = size - Vec3::Constant(gap) - hi;
      if (params.periodic) {
        from.head<2>().setZero();
        to.head<2>() = size.head<2>();
      }
      if ((to - from).minCoeff() < 0) continue;
      Placed candidate;
      candidate.pose.position = from + u.cwiseProduct(to - from);
      candidate.pose.orientation = q;
      if (params.periodic) config.box.wrap(candidate.pose.position);  // u < 1, but rounding
      // The walls again, with the vertices as Pose::toWorld computes them (rounding).
      bool inside = true;
      for (const Vec3& v : prism.vertices()) {
        const Vec3 w = candidate.pose.toWorld(v);
        for (int k = params.periodic ? 2 : 0; k < 3 && inside; ++k)
          inside = !(w[k] < gap) && !(size[k] - w[k] < gap);
        if (!inside) break;
      }
      if (!inside) continue;
      candidate.normal = q * Vec3::UnitZ();
      candidate.boundingRadius = prism.boundingRadius();
      candidate.halfThickness = prism.halfThickness();
      candidate.prism = &prism;
      const bool free = grid.forNeighbours(candidate.pose.position, [&](int j) {
        return params.periodic ? farEnoughPeriodic(placed[j], candidate, gap, size)
                               : farEnough(placed[j], candidate, gap);
      });
      if (!free) continue;
      grid.insert(candidate.pose.position, i);
      placed.push_back(candidate);
      config.positions.push_back(candidate.pose.position);
      config.orientations.push_back(q);
      done = true;
    }
    if (!done) {
      std::ostringstream out;
      out << "generation: could not place platelet " << i << " of " << count << " after "
          << params.maxAttemptsPerPlatelet << " attempts at void ratio " << params.voidRatio
          << " (box " << lateral << " x " << lateral << " x " << height << " nm, minimum gap "
          << gap << " nm); use a larger lateral size or a larger void ratio";
      return Result<Configuration>::failure(out.str());
    }
  }
  return Result<Configuration>::success(std::move(config));
}

}  // namespace claydem::engine
