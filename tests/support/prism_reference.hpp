// Test fixtures for closest-point queries between placed prisms: an independent brute-force
// exact distance, an on-the-solid check, prism builders and random placements.
//
// Brute force: for two separated convex polytopes the minimum distance is attained by a
// vertex of one against a facet of the other (with the foot of the perpendicular inside
// the facet) or by an edge of one against an edge of the other. The minimum over all such
// feature pairs is therefore exact; it costs O(V F + E^2) and shares no code with GJK.
// Lengths in nm.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geometry/convex_polygon.hpp"
#include "geometry/prism.hpp"
#include "geometry/types.hpp"

namespace claydem::testing {

using geometry::ConvexPolygon;
using geometry::Prism;

// A right prism on a regular octagon of circumradius r; vertex k at angle phase + k pi/4.
inline Prism octagonPrism(double circumradius, double thickness,
                          double phase = std::numbers::pi / 8) {
  std::vector<Vec2> v;
  for (int k = 0; k < 8; ++k) {
    const double a = phase + k * std::numbers::pi / 4;
    v.emplace_back(circumradius * std::cos(a), circumradius * std::sin(a));
  }
  return Prism::create(ConvexPolygon::create(v).value(), thickness).value();
}

// A value in scientific notation for RecordProperty (std::to_string prints 0.000000).
inline std::string scientific(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

inline Quat axisAngle(const Vec3& axis, double angle) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

// Uniformly distributed rotation (Shoemake's method).
inline Quat randomRotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = 2 * std::numbers::pi * u(rng), u3 = 2 * std::numbers::pi * u(rng);
  const double s1 = std::sqrt(1 - u1), s2 = std::sqrt(u1);
  return Quat(s1 * std::cos(u2), s1 * std::sin(u2), s2 * std::sin(u3), s2 * std::cos(u3))
      .normalized();
}

inline Vec3 randomUnitVector(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 v;
  do {
    v = Vec3(g(rng), g(rng), g(rng));
  } while (v.norm() < 1e-3);
  return v.normalized();
}

struct ReferenceDistance {
  double distance = std::numeric_limits<double>::infinity();
  Vec3 pointOn1 = Vec3::Zero();
  Vec3 pointOn2 = Vec3::Zero();
  Vec3 normal() const { return (pointOn1 - pointOn2).normalized(); }  // from 2 to 1
};

namespace detail {

struct WorldPolytope {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;  // vertex indices around each face
  std::vector<Vec3> faceNormals;        // outward unit normals
  std::vector<std::pair<int, int>> edges;
};

inline WorldPolytope placePrism(const Prism& prism, const Pose& pose) {
  WorldPolytope p;
  const int n = prism.edgeCount();
  for (const Vec3& v : prism.vertices()) p.vertices.push_back(pose.toWorld(v));
  std::vector<int> bottom, top;
  for (int i = 0; i < n; ++i) {
    bottom.push_back(i);
    top.push_back(n + i);
  }
  p.faces.push_back(bottom);
  p.faceNormals.push_back(pose.toWorldDirection(-Vec3::UnitZ()));
  p.faces.push_back(top);
  p.faceNormals.push_back(pose.toWorldDirection(Vec3::UnitZ()));
  const auto& poly = prism.polygon().vertices();
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    p.faces.push_back({i, j, n + j, n + i});
    const Vec2 e = poly[j] - poly[i];  // counter-clockwise: outward normal is (e_y, -e_x)
    p.faceNormals.push_back(pose.toWorldDirection(Vec3(e.y(), -e.x(), 0).normalized()));
    p.edges.emplace_back(i, j);
    p.edges.emplace_back(n + i, n + j);
    p.edges.emplace_back(i, n + i);
  }
  return p;
}

inline Vec3 closestOnSegment(const Vec3& x, const Vec3& p, const Vec3& q) {
  const Vec3 e = q - p;
  const double t = std::clamp((x - p).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return p + t * e;
}

inline void consider(ReferenceDistance& best, const Vec3& on1, const Vec3& on2) {
  const double d = (on1 - on2).norm();
  if (d < best.distance) {
    best.distance = d;
    best.pointOn1 = on1;
    best.pointOn2 = on2;
  }
}

// Vertex x against every face of polytope p: report(foot) for each face whose
// perpendicular foot from x lands inside the face.
template <class F>
void vertexFaces(const Vec3& x, const WorldPolytope& p, F&& report) {
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    const Vec3& nrm = p.faceNormals[f];
    const auto& idx = p.faces[f];
    const Vec3 foot = x - nrm * nrm.dot(x - p.vertices[idx[0]]);
    // The face's vertex order may run either way about its normal (the bottom facet is
    // clockwise about -z), so each edge's inward side is taken towards the face centre.
    Vec3 centre = Vec3::Zero();
    for (int i : idx) centre += p.vertices[i];
    centre /= static_cast<double>(idx.size());
    bool inside = true;
    for (std::size_t k = 0; k < idx.size() && inside; ++k) {
      const Vec3& a = p.vertices[idx[k]];
      const Vec3& b = p.vertices[idx[(k + 1) % idx.size()]];
      Vec3 inward = nrm.cross(b - a);
      if (inward.dot(centre - a) < 0) inward = -inward;
      if (inward.dot(foot - a) < 0) inside = false;
    }
    if (inside) report(foot);
  }
}

}  // namespace detail

// Exact distance and closest points between two separated placed prisms.
inline ReferenceDistance bruteForceDistance(const Prism& prism1, const Pose& pose1,
                                            const Prism& prism2, const Pose& pose2) {
  const detail::WorldPolytope p1 = detail::placePrism(prism1, pose1);
  const detail::WorldPolytope p2 = detail::placePrism(prism2, pose2);
  ReferenceDistance best;
  for (const Vec3& x : p1.vertices) {
    detail::vertexFaces(x, p2, [&](const Vec3& foot) { detail::consider(best, x, foot); });
  }
  for (const Vec3& x : p2.vertices) {
    detail::vertexFaces(x, p1, [&](const Vec3& foot) { detail::consider(best, foot, x); });
  }
  for (const auto& [i1, j1] : p1.edges) {
    const Vec3 &a = p1.vertices[i1], &b = p1.vertices[j1];
    for (const auto& [i2, j2] : p2.edges) {
      const Vec3 &c = p2.vertices[i2], &d = p2.vertices[j2];
      // Endpoint against segment (covers parallel segments and clamped minima) ...
      detail::consider(best, a, detail::closestOnSegment(a, c, d));
      detail::consider(best, b, detail::closestOnSegment(b, c, d));
      detail::consider(best, detail::closestOnSegment(c, a, b), c);
      detail::consider(best, detail::closestOnSegment(d, a, b), d);
      // ... and the interior critical point of two non-parallel lines.
      const Vec3 e1 = b - a, e2 = d - c, r = a - c;
      const double aa = e1.dot(e1), bb = e1.dot(e2), cc = e2.dot(e2);
      const double dd = e1.dot(r), ee = e2.dot(r);
      const double den = aa * cc - bb * bb;
      if (den > 1e-12 * aa * cc) {
        const double s = (bb * ee - cc * dd) / den;
        const double t = (aa * ee - bb * dd) / den;
        if (s > 0 && s < 1 && t > 0 && t < 1) detail::consider(best, a + s * e1, c + t * e2);
      }
    }
  }
  return best;
}

// Signed distance from x to the placed prism's boundary, negative inside [nm]. Used to
// check that a reported closest point lies on the solid (value ~ 0).
inline double signedDistanceToPrism(const Prism& prism, const Pose& pose, const Vec3& x) {
  const Vec3 y = pose.orientation.conjugate() * (x - pose.position);
  double outside = std::abs(y.z()) - prism.halfThickness();
  const auto& v = prism.polygon().vertices();
  const int n = prism.edgeCount();
  for (int i = 0; i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    const Vec2 outward = Vec2(e.y(), -e.x()).normalized();
    outside = std::max(outside, outward.dot(Vec2(y.x(), y.y()) - v[i]));
  }
  return outside;  // max of plane distances: exact inside, a lower bound outside
}

// Support extent of a placed prism along a world direction n: max of n.x over the prism.
inline double supportAlong(const Prism& prism, const Pose& pose, const Vec3& n) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : prism.vertices()) best = std::max(best, n.dot(pose.toWorld(v)));
  return best;
}

// ---------------------------------------------------------------------------------------
// Configurations whose exact distance is known in closed form.

struct AnalyticCase {
  std::string name;
  Prism prism1;
  Pose pose1;
  Prism prism2;
  Pose pose2;
  double distance = 0;          // exact [nm]
  Vec3 normal = Vec3::UnitZ();  // exact, from 2 to 1
  bool uniquePoints = false;    // closest points unique (then pointOn1/2 are exact)
  Vec3 pointOn1 = Vec3::Zero();
  Vec3 pointOn2 = Vec3::Zero();
};

// Applies the rigid motion x -> rot x + shift to a whole configuration.
inline AnalyticCase moved(AnalyticCase c, const Quat& rot, const Vec3& shift,
                          const std::string& tag) {
  auto move = [&](Pose& p) {
    p.position = rot * p.position + shift;
    p.orientation = (rot * p.orientation).normalized();
  };
  move(c.pose1);
  move(c.pose2);
  c.normal = rot * c.normal;
  c.pointOn1 = rot * c.pointOn1 + shift;
  c.pointOn2 = rot * c.pointOn2 + shift;
  c.name += tag;
  return c;
}

// Lowest vertex of a prism (body frame) after rotation q: the vertex minimising (q v).z.
inline Vec3 lowestVertex(const Prism& prism, const Quat& q, const Vec3& axis) {
  Vec3 best = prism.vertices()[0];
  for (const Vec3& v : prism.vertices()) {
    if ((q * v).dot(axis) < (q * best).dot(axis)) best = v;
  }
  return best;
}

// Every analytic configuration, each also under two rigid motions of the whole pair (one
// of them far from the origin, as in a large box).
inline std::vector<AnalyticCase> analyticCases() {
  const double pi = std::numbers::pi;
  const std::vector<double> gaps = {0.5, 1.0, 2.0, 5.0, 10.0};
  // (circumradius, thickness) pairs: widths 0.5-1 um, thickness 40-60 nm.
  const std::vector<std::pair<double, double>> sizes = {{250, 40}, {375, 50}, {500, 60}};
  std::vector<AnalyticCase> base;

  for (std::size_t si = 0; si < sizes.size(); ++si) {
    const auto [r2, t2] = sizes[si];
    const auto [r1, t1] = sizes[(si + 1) % sizes.size()];
    const Prism lower = octagonPrism(r2, t2);
    for (double gap : gaps) {
      const std::string tag = " r1=" + std::to_string(r1) + " gap=" + std::to_string(gap);

      // Parallel facets: prism 1 stacked on prism 2, turned by psi about z (or flipped
      // over), shifted sideways by less than half a radius. Distance = gap along +z.
      for (double psi : {0.0, 0.2, pi / 8, pi / 4}) {
        for (bool flip : {false, true}) {
          AnalyticCase c{"parallel psi=" + std::to_string(psi) + (flip ? " flipped" : "") + tag,
                         octagonPrism(r1, t1, pi / 8), Pose{}, lower, Pose{}};
          c.pose1.orientation = axisAngle(Vec3::UnitZ(), psi);
          if (flip) c.pose1.orientation = c.pose1.orientation * axisAngle(Vec3::UnitX(), pi);
          c.pose1.position = Vec3(0.37 * r2, -0.21 * r2, 0.5 * (t1 + t2) + gap);
          c.distance = gap;
          c.normal = Vec3::UnitZ();
          base.push_back(c);
        }
      }

      // Tilted by theta about y above the flat prism: the lowest point of prism 1 is put
      // at height gap above the top facet, over a point inside the facet. All of prism 1 is
      // then above z = t2/2 + gap and prism 2 below z = t2/2: distance = gap, normal +z.
      // theta = 90 deg stands the platelet on an edge face (phase pi/8) or on a lateral
      // edge (phase 0).
      for (double thetaDeg : {0.5, 2.0, 10.0, 30.0, 45.0, 60.0, 89.0, 90.0}) {
        for (double phase : {0.0, pi / 8}) {
          AnalyticCase c{
              "tilted theta=" + std::to_string(thetaDeg) + " phase=" + std::to_string(phase) + tag,
              octagonPrism(r1, t1, phase), Pose{}, lower, Pose{}};
          const Quat q = axisAngle(Vec3::UnitY(), thetaDeg * pi / 180);
          const Vec3 low = q * lowestVertex(c.prism1, q, Vec3::UnitZ());
          const Vec3 target(0.3 * r2, -0.2 * r2, 0.5 * t2 + gap);
          c.pose1.orientation = q;
          c.pose1.position = target - low;
          c.distance = gap;
          c.normal = Vec3::UnitZ();
          // A single lowest vertex (generic tilt, phase 0 puts a vertex on +x) is the
          // unique closest point, straight above its foot on the facet.
          if (phase == 0.0 && thetaDeg < 90.0) {
            c.uniquePoints = true;
            c.pointOn1 = target;
            c.pointOn2 = target - gap * Vec3::UnitZ();
          }
          base.push_back(c);
        }
      }

      // Vertex against a lateral face: prism 2's lateral face with outward normal +x lies
      // in the plane x = r2 cos(pi/8) (the apothem). Prism 1, in a generic orientation, has
      // its vertex of smallest x at apothem + gap over a point inside that face.
      {
        AnalyticCase c{"vertex-lateral-face" + tag, octagonPrism(r1, t1, 0.1), Pose{}, lower,
                       Pose{}};
        const Quat q = axisAngle(Vec3(1, 2, 3), 0.7);
        const Vec3 low = q * lowestVertex(c.prism1, q, Vec3::UnitX());
        const double apothem = r2 * std::cos(pi / 8);
        const Vec3 target(apothem + gap, 0.3 * r2 * std::sin(pi / 8), 0.2 * t2);
        c.pose1.orientation = q;
        c.pose1.position = target - low;
        c.distance = gap;
        c.normal = Vec3::UnitX();
        c.uniquePoints = true;
        c.pointOn1 = target;
        c.pointOn2 = target - gap * Vec3::UnitX();
        base.push_back(c);
      }

      // Edge against edge. Prism 2's edge between its top facet and its +x lateral face
      // runs along e = +y through P2 = (a2, 0, t2/2); its normal cone spans +x..+z, with
      // bisector u = (x + z)/sqrt 2. Prism 1 (same construction, P1 = (a1, 0, t1/2)) is
      // turned by Q, which maps (e, u, e x u) to (e x u, -u, e), then by phi about u, and
      // placed so that Q P1 + c1 = P2 + gap u. Because Q^T u = -u, prism 1 lies in
      // u.x >= u.P2 + gap and prism 2 in u.x <= u.P2: distance = gap along u, attained
      // between the two edges, which cross at angle 90 deg - phi (parallel at phi = 90).
      for (double phiDeg : {0.0, 30.0, 60.0, 85.0, 90.0}) {
        AnalyticCase c{"edge-edge phi=" + std::to_string(phiDeg) + tag,
                       octagonPrism(r1, t1, pi / 8), Pose{}, lower, Pose{}};
        const Vec3 e = Vec3::UnitY();
        const Vec3 u = Vec3(1, 0, 1).normalized();
        Mat3 from, to;
        from << e, u, e.cross(u);
        to << e.cross(u), -u, e;
        const Mat3 rotQ =
            axisAngle(u, phiDeg * pi / 180).toRotationMatrix() * to * from.transpose();
        const Vec3 p2(r2 * std::cos(pi / 8), 0, 0.5 * t2);
        const Vec3 p1(r1 * std::cos(pi / 8), 0, 0.5 * t1);
        c.pose1.orientation = Quat(rotQ).normalized();
        c.pose1.position = p2 + gap * u - rotQ * p1;
        c.distance = gap;
        c.normal = u;
        if (phiDeg < 90.0) {
          c.uniquePoints = true;
          c.pointOn1 = p2 + gap * u;
          c.pointOn2 = p2;
        }
        base.push_back(c);
      }
    }
  }

  std::vector<AnalyticCase> all;
  for (const AnalyticCase& c : base) {
    all.push_back(c);
    all.push_back(moved(c, axisAngle(Vec3(1, 2, 3), 1.1), Vec3(1234.5, -2.0e4, 5.0e3), " [moved]"));
    all.push_back(
        moved(c, axisAngle(Vec3(-0.3, 0.8, 0.1), 2.7), Vec3(-8.0e4, 6.5e4, 9.9e4), " [far]"));
  }
  return all;
}

// ---------------------------------------------------------------------------------------
// Random near pairs at an exactly known gap.

enum class PairKind { kRandom, kNearParallel, kParallel, kPerpendicular };

struct RandomPair {
  int prism1 = 0;  // indices into the prism list given to randomNearPairs
  int prism2 = 0;
  Pose pose1;
  Pose pose2;
  double distance = 0;  // exact [nm], verified by brute force
  PairKind kind = PairKind::kRandom;
};

// count pairs of the given prisms at gaps uniform in [gapMin, gapMax], cycling through the
// kinds: arbitrary orientations; near-parallel (tilt <= 10 deg) stacked; exactly parallel
// (theta = 0, possibly flipped) stacked; exactly perpendicular (theta = 90 deg).
//
// Placement: prism 1 is put along a direction n at slab separation g0 > 0 from prism 2,
// the brute force gives the distance d and the (unique) closest-point direction N, and
// prism 1 is moved by (gap - d) N. Moving a separated convex body along N changes the
// distance by exactly that amount (the old closest pair and the slab bound along N both
// move by it), so the distance is exactly gap; the brute force re-checks it.
inline std::vector<RandomPair> randomNearPairs(const std::vector<Prism>& prisms, int count,
                                               std::uint64_t seed, double gapMin = 0.5,
                                               double gapMax = 10.0) {
  const double pi = std::numbers::pi;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(prisms.size()) - 1);
  std::vector<RandomPair> out;
  out.reserve(count);
  for (int k = 0; k < count; ++k) {
    RandomPair c;
    c.kind = static_cast<PairKind>(k % 4);
    c.prism1 = pick(rng);
    c.prism2 = pick(rng);
    const Prism& a = prisms[c.prism1];
    const Prism& b = prisms[c.prism2];
    c.pose2.orientation = randomRotation(rng);
    c.pose2.position = Vec3(2e3 * (u01(rng) - 0.5), 2e3 * (u01(rng) - 0.5), 2e3 * (u01(rng) - 0.5));
    const Vec3 z2 = c.pose2.orientation * Vec3::UnitZ();
    const Quat spin = axisAngle(Vec3::UnitZ(), 2 * pi * u01(rng));
    Vec3 n;
    switch (c.kind) {
      case PairKind::kRandom:
        c.pose1.orientation = randomRotation(rng);
        n = randomUnitVector(rng);
        break;
      case PairKind::kNearParallel:
        c.pose1.orientation =
            c.pose2.orientation *
            axisAngle(randomUnitVector(rng).cross(Vec3::UnitZ()), 10 * pi / 180 * u01(rng)) * spin;
        n = (z2 + 0.3 * randomUnitVector(rng)).normalized();
        break;
      case PairKind::kParallel:
        c.pose1.orientation = c.pose2.orientation * spin;
        if (u01(rng) < 0.5)
          c.pose1.orientation = c.pose1.orientation * axisAngle(Vec3::UnitX(), pi);
        n = (z2 + 0.3 * randomUnitVector(rng)).normalized();
        break;
      case PairKind::kPerpendicular:
        c.pose1.orientation = c.pose2.orientation * spin * axisAngle(Vec3::UnitX(), pi / 2);
        n = (z2 + 0.5 * randomUnitVector(rng)).normalized();
        break;
    }
    c.pose1.orientation.normalize();
    if (u01(rng) < 0.5) n = -n;
    // Slab separation g0 along n (supportAlong is relative to where the body sits).
    c.pose1.position = c.pose2.position;
    const double reach = supportAlong(b, c.pose2, n) + supportAlong(a, c.pose1, -n);
    c.pose1.position = c.pose2.position + (reach + 5.0) * n;
    const double gap = gapMin + (gapMax - gapMin) * u01(rng);
    const ReferenceDistance first = bruteForceDistance(a, c.pose1, b, c.pose2);
    c.pose1.position += (gap - first.distance) * first.normal();
    c.distance = gap;
    out.push_back(c);
  }
  return out;
}

}  // namespace claydem::testing
