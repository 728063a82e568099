// The run guards (engine/core/guards.hpp, docs/guards.md). Every check is a plain loop in
// index order over data the step already produced, so the guards cost O(N + pairs) per step
// and find the same first violation for any number of threads. Nothing is allocated unless
// a check fails: the message is built only then.
#include "engine/core/guards.hpp"

#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>
#include <utility>

#include "engine/core/simulation.hpp"

namespace claydem::engine {
namespace {

constexpr std::array<const char*, 6> kWallNames = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
constexpr std::array<char, 3> kAxisNames = {'x', 'y', 'z'};

const char* wallName(int wall) { return kWallNames[static_cast<std::size_t>(wall)]; }

// A message line "<kind>: step <n>: <subject>: <details>". Twelve significant digits, so a
// value just beyond its limit does not print equal to it.
struct MessageBuilder {
  std::ostringstream out;
  MessageBuilder(GuardKind kind, long long step) {
    out << std::setprecision(12) << toString(kind) << ": step " << step << ": ";
  }
};

// A vector as "(x, y, z)" (Eigen's own stream operator prints a column).
struct Components {
  const Vec3& v;
};
std::ostream& operator<<(std::ostream& os, const Components& c) {
  return os << '(' << c.v.x() << ", " << c.v.y() << ", " << c.v.z() << ')';
}

GuardViolation makeViolation(GuardKind kind, long long step, int body1, int body2, int wall,
                             double value, double limit, std::string message) {
  GuardViolation v;
  v.kind = kind;
  v.step = step;
  v.body1 = body1;
  v.body2 = body2;
  v.wall = wall;
  v.value = value;
  v.limit = limit;
  v.message = std::move(message);
  return v;
}

std::optional<GuardViolation> findNonFinite(const Simulation& sim) {
  const long long step = sim.stepCount();
  const std::vector<PairRecord>& records = sim.pairRecords();
  const std::vector<PairResult>& results = sim.pairResults();
  for (std::size_t k = 0; k < results.size(); ++k) {
    const PairResult& r = results[k];
    const int i = records[k].body1, j = records[k].body2;
    const char* what = "force";
    const char* unit = "pN";
    int on = i;
    const Vec3* value = &r.force1;
    if (r.force1.allFinite()) {
      what = "torque";
      unit = "pN nm";
      if (!r.torque1.allFinite()) {
        value = &r.torque1;
      } else if (!r.torque2.allFinite()) {
        on = j;
        value = &r.torque2;
      } else {
        continue;
      }
    }
    MessageBuilder m(GuardKind::NonFinite, step);
    m.out << "pair (" << i << ", " << j << "): " << what << " on platelet " << on << " = "
          << Components{*value} << ' ' << unit;
    return makeViolation(GuardKind::NonFinite, step, i, j, -1, 0, 0, m.out.str());
  }

  const Configuration& c = sim.configuration();
  const std::size_t n = c.size();
  if (sim.params().walls) {
    const auto& walls = sim.wallContacts();
    for (std::size_t i = 0; i < n; ++i) {
      for (int w = 0; w < 6; ++w) {
        const physics::WallContactForce* near = walls.find(i, static_cast<Wall>(w));
        if (near == nullptr) continue;  // beyond reach: not evaluated
        const physics::WallContactForce& f = *near;
        const bool forceBad = !f.force.allFinite();
        if (!forceBad && f.point.allFinite()) continue;
        MessageBuilder m(GuardKind::NonFinite, step);
        m.out << "platelet " << i << " on wall " << wallName(w) << ": contact "
              << (forceBad ? "force = " : "point = ") << Components{forceBad ? f.force : f.point}
              << (forceBad ? " pN" : " nm");
        return makeViolation(GuardKind::NonFinite, step, static_cast<int>(i), -1, w, 0, 0,
                             m.out.str());
      }
    }
  }

  const std::vector<Vec3>& velocity = sim.velocities();
  const std::vector<Vec3>& omega = sim.angularVelocities();
  for (std::size_t i = 0; i < n; ++i) {
    const Quat& q = c.orientations[i];
    const bool positionBad = !c.positions[i].allFinite();
    const bool orientationBad = !q.coeffs().allFinite();
    const bool velocityBad = !velocity[i].allFinite();
    const bool omegaBad = !omega[i].allFinite();
    if (!(positionBad || orientationBad || velocityBad || omegaBad)) continue;
    MessageBuilder m(GuardKind::NonFinite, step);
    m.out << "platelet " << i << ": ";
    if (positionBad) {
      m.out << "position = " << Components{c.positions[i]} << " nm";
    } else if (orientationBad) {
      m.out << "orientation (w, x, y, z) = (" << q.w() << ", " << q.x() << ", " << q.y() << ", "
            << q.z() << ')';
    } else if (velocityBad) {
      m.out << "velocity = " << Components{velocity[i]} << " nm/ns";
    } else {
      m.out << "angular velocity = " << Components{omega[i]} << " rad/ns";
    }
    return makeViolation(GuardKind::NonFinite, step, static_cast<int>(i), -1, -1, 0, 0,
                         m.out.str());
  }
  return std::nullopt;
}

std::optional<GuardViolation> findDeepOverlap(const Simulation& sim, const GuardParams& params) {
  const long long step = sim.stepCount();
  const Configuration& c = sim.configuration();
  const PlateletLibrary& library = sim.library();
  const auto thickness = [&](std::size_t body) {
    return library[c.templateIds[body]].prism->thickness();
  };
  const std::vector<PairRecord>& records = sim.pairRecords();
  const std::vector<PairResult>& results = sim.pairResults();
  for (std::size_t k = 0; k < results.size(); ++k) {
    const PairResult& r = results[k];
    if (!r.contact) continue;
    const int i = records[k].body1, j = records[k].body2;
    const double thinner =
        std::min(thickness(static_cast<std::size_t>(i)), thickness(static_cast<std::size_t>(j)));
    const double limit = params.maxOverlapFraction * thinner;
    if (!(r.overlap > limit)) continue;
    MessageBuilder m(GuardKind::DeepOverlap, step);
    m.out << "pair (" << i << ", " << j << "): overlap " << r.overlap << " nm exceeds the limit "
          << limit << " nm (" << params.maxOverlapFraction
          << " of the thinner platelet's thickness " << thinner << " nm)";
    return makeViolation(GuardKind::DeepOverlap, step, i, j, -1, r.overlap, limit, m.out.str());
  }

  if (!sim.params().walls) return std::nullopt;
  const auto& walls = sim.wallContacts();
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double t = thickness(i);
    const double limit = params.maxOverlapFraction * t;
    for (int w = 0; w < 6; ++w) {
      const physics::WallContactForce* near = walls.find(i, static_cast<Wall>(w));
      if (near == nullptr) continue;  // beyond reach: no contact
      const physics::WallContactForce& f = *near;
      if (!f.contact || !(f.overlap > limit)) continue;
      MessageBuilder m(GuardKind::DeepOverlap, step);
      m.out << "platelet " << i << " and wall " << wallName(w) << ": overlap " << f.overlap
            << " nm exceeds the limit " << limit << " nm (" << params.maxOverlapFraction
            << " of the platelet's thickness " << t << " nm)";
      return makeViolation(GuardKind::DeepOverlap, step, static_cast<int>(i), -1, w, f.overlap,
                           limit, m.out.str());
    }
  }
  return std::nullopt;
}

std::optional<GuardViolation> findOutsideBox(const Simulation& sim, const GuardParams& params) {
  if (!sim.params().walls) return std::nullopt;
  const long long step = sim.stepCount();
  const Configuration& c = sim.configuration();
  const Box& box = sim.box();
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& x = c.positions[i];
    for (int w = box.periodic ? 4 : 0; w < 6; ++w) {  // periodic: no side walls
      const int axis = w / 2;
      const bool upper = w % 2 == 1;
      const double face = upper ? box.upper[axis] : box.lower[axis];
      // How far the centroid lies beyond the inner face, outwards positive.
      const double beyond = upper ? x[axis] - face : face - x[axis];
      if (!(beyond > params.boxTolerance)) continue;
      MessageBuilder m(GuardKind::LeftBox, step);
      m.out << "platelet " << i << ": centroid " << beyond << " nm beyond wall " << wallName(w)
            << " (" << kAxisNames[static_cast<std::size_t>(axis)] << " = " << x[axis]
            << " nm, inner face at " << face << " nm, tolerance " << params.boxTolerance << " nm)";
      return makeViolation(GuardKind::LeftBox, step, static_cast<int>(i), -1, w, beyond,
                           params.boxTolerance, m.out.str());
    }
  }
  return std::nullopt;
}

}  // namespace

const char* toString(GuardKind kind) {
  switch (kind) {
    case GuardKind::NonFinite:
      return "non-finite";
    case GuardKind::DeepOverlap:
      return "deep overlap";
    case GuardKind::LeftBox:
      return "left the box";
  }
  return "unknown guard";
}

std::optional<GuardViolation> checkGuards(const Simulation& simulation, const GuardParams& params) {
  if (!params.enabled) return std::nullopt;
  if (auto v = findNonFinite(simulation)) return v;
  if (auto v = findDeepOverlap(simulation, params)) return v;
  return findOutsideBox(simulation, params);
}

}  // namespace claydem::engine
