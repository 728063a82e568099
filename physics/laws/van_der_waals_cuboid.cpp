// Van der Waals attraction at large inclination: the edge-to-face cuboid (paper Eq. 12,
// Figure 7; SPEC 6), and the exact integral of the slab kernel f(h) (Eq. 8) over a
// parallelepiped on which h is linear.
//
// The integral. Write a point of the box as r = corner + a e1 + b e2 + c e3, a, b, c in
// [0, 1]; then h = h_c + a p1 + b p2 + c p3 with p_i = n . e_i and dV = |det(e1, e2, e3)|
// da db dc. The force on platelet 1 is -(int f dV) n, and its moment about the corner is
//   int (r - corner) x (-f n) dV = n x (int (r - corner) f dV),
// so four numbers are needed: M0 = int f da db dc and the first moments int a f, int b f,
// int c f (each multiplied by its edge vector).
//
// Each is a nested 1-D integral along the three box directions. Along one direction with
// rate p (physics/ladder_integral.hpp, the ladder T_0 = f, T_k = int_h^inf T_{k-1}):
//   int_0^1 T_m(h0 + p u) du   = [T_{m+1}(h0) - T_{m+1}(h0 + p)] / p
//   int_0^1 u T_m(h0 + p u) du = T_{m+2}(h0) / p^2 - T_{m+1}(h0 + p) / p - T_{m+2}(h0 + p) / p^2
// and the remaining directions are integrated over each of those end values (h0 shifted to
// h0 + p at the far end). With all three directions in closed form this is Eq. 12: the
// signed sum of T_3 over the 8 vertices divided by p1 p2 p3. The closed form is 0/0 as
// p -> 0 (an edge parallel to the plane, theta = 90 deg exactly): where the separation
// changes by less than the kernel's smooth length along the direction, that
// direction is integrated by Gauss-Legendre instead, evaluating the remaining
// directions' integral at each node, with 2, 4 or 8 nodes by the rule of
// physics/ladder_integral.hpp (visitQuadratureNodes: r = p / h0 <= 2e-3, <= 0.1, <= 1).
// That rule's bound holds here: the remaining directions' integral, as a function of the
// separation h0 + p u of the node, is analytic except where the box reaches h = 0, the same
// singularity as T_k(h) itself (rates are >= 0, so the inner box lies at h >= h0 + p u). Either
// branch is accurate, so the result is continuous across the switch. The deepest level reached is
// T_4 (three closed-form directions, one of them with the linear weight), the ladder's highest.
//
// Two preparations keep both branches well conditioned:
//  - Directions with p < 0 are reflected (u -> 1 - u) so that every rate is >= 0 and the
//    corner of the reflected box is its lowest point. Then the smaller end of every 1-D
//    segment is the one that decides the branch, and each closed-form difference
//    T(h0) - T(h0 + p) has p >= smoothLength(h0) = h0, i.e. T(h0 + p) <= T(2 h0): no
//    catastrophic cancellation. The first moment of a reflected direction is M0 - int u' f.
//  - Directions are ordered by decreasing rate, so the steep directions take the cheap
//    closed-form branch first (2 end values) and the flat ones the quadrature last.
//
// Units: lengths nm, f in pN/nm^3 (A in zJ), force pN, moment pN nm.
#include "physics/laws/van_der_waals_cuboid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "geometry/polygon_clip.hpp"
#include "physics/ladder_integral.hpp"
#include "physics/laws/separation_floor.hpp"

namespace claydem::physics {
namespace {

static_assert(VanDerWaalsSlabLadder::kMaxLevel >= 4, "three directions with a linear weight");

// The slab 2' is infinite, so a box reaching its plane (h <= 0, e.g. a corner of platelet 1
// beside the edge of platelet 2 and below its facet plane) would get an infinite attraction.
// The cut-off shift (SPEC 7) prevents that for ordinary contacts; otherwise the whole box is
// lifted so that its lowest point sits at kMinSeparation (physics/laws/separation_floor.hpp),
// which keeps the result finite (and very large), as every kernel does.

constexpr int kDirections = 3;

// moments[0] = int T_level(h0 + sum_i p_i u_i) over u_d..u_2 in [0, 1]; when withFirst,
// moments[1 + i] (i >= d) = the same with the weight u_i. Rates are >= 0.
using BoxMoments = std::array<double, 1 + kDirections>;

// The last direction (d = kDirections - 1) of boxMoments, with its end values read from the
// ladder directly instead of through one more level of the recursion (most of the calls are
// here): the same operations in the same order, so the same result.
BoxMoments lastDirection(const VanDerWaalsSlabLadder& ladder, int level, double h0, double p,
                         bool withFirst) {
  constexpr int d = kDirections - 1;
  BoxMoments out{};
  if (p <= ladder.smoothLength(h0)) {
    visitQuadratureNodes(ladder, h0, p, 1.0, [&](double u, double w) {
      const double inner = ladder.value(level, h0 + p * u);
      out[0] += w * inner;
      if (withFirst) out[1 + d] += w * u * inner;
    });
    return out;
  }
  const double invP = 1.0 / p;
  const double hi = ladder.value(level + 1, h0 + p);
  out[0] = (ladder.value(level + 1, h0) - hi) * invP;
  if (withFirst) {
    const double lo2 = ladder.value(level + 2, h0), hi2 = ladder.value(level + 2, h0 + p);
    out[1 + d] = (lo2 - hi2) * invP * invP - hi * invP;
  }
  return out;
}

BoxMoments boxMoments(const VanDerWaalsSlabLadder& ladder, int level, double h0,
                      const std::array<double, kDirections>& rates, int d, bool withFirst) {
  if (d == kDirections - 1) return lastDirection(ladder, level, h0, rates[d], withFirst);
  BoxMoments out{};
  const double p = rates[d];
  // Rates are >= 0, so h0 is the segment's lower end. The nested closed forms compound their
  // cancellations, so this kernel keeps the strict switch p <= smoothLength(h0) (not the
  // ladder's kClosedFormAbove) and the argument above holds.
  if (p <= ladder.smoothLength(h0)) {
    // Nearly parallel direction: Gauss-Legendre along u_d of the remaining directions'
    // integral (8 nodes up to r = p / h0 = 1, 4 below 0.1, 2 below 2e-3: a direction that
    // changes the separation by a few percent, as the cuboid's shallow edge does at its far
    // corners, needs no more than 4).
    visitQuadratureNodes(ladder, h0, p, 1.0, [&](double u, double w) {
      const BoxMoments inner = boxMoments(ladder, level, h0 + p * u, rates, d + 1, withFirst);
      out[0] += w * inner[0];
      if (withFirst) {
        out[1 + d] += w * u * inner[0];
        for (int i = d + 1; i < kDirections; ++i) out[1 + i] += w * inner[1 + i];
      }
    });
    return out;
  }
  // Closed form along u_d: each T_m becomes end values of T_{m+1} (and T_{m+2} for the
  // weight u_d), each integrated over the remaining directions.
  const double invP = 1.0 / p;
  const BoxMoments lo = boxMoments(ladder, level + 1, h0, rates, d + 1, withFirst);
  const BoxMoments hi = boxMoments(ladder, level + 1, h0 + p, rates, d + 1, withFirst);
  out[0] = (lo[0] - hi[0]) * invP;
  if (withFirst) {
    for (int i = d + 1; i < kDirections; ++i) out[1 + i] = (lo[1 + i] - hi[1 + i]) * invP;
    const BoxMoments lo2 = boxMoments(ladder, level + 2, h0, rates, d + 1, false);
    const BoxMoments hi2 = boxMoments(ladder, level + 2, h0 + p, rates, d + 1, false);
    out[1 + d] = (lo2[0] - hi2[0]) * invP * invP - hi[0] * invP;
  }
  return out;
}

// Outward normal of the lateral face on polygon edge (i, i + 1), body frame. The polygon is
// counter-clockwise, so the outward normal of edge direction (dx, dy) is (dy, -dx).
Vec3 lateralOutwardNormal(const geometry::ConvexPolygon& polygon, int i) {
  const auto& v = polygon.vertices();
  const int n = polygon.size();
  const Vec2 edge = v[(i + 1) % n] - v[i];
  return Vec3(edge.y(), -edge.x(), 0.0).normalized();
}

}  // namespace

Parallelepiped edgeToFaceCuboid(const geometry::Prism& prism1, const Pose& pose1,
                                const SlabPlane& plane) {
  const std::vector<Vec3>& vertices = prism1.vertices();  // bottom facet, then top
  const int n = prism1.edgeCount();

  // E: the vertex nearest to the plane (ties: the lowest index).
  int e = 0;
  double lowest = plane.distance(pose1.toWorld(vertices[0]));
  for (int i = 1; i < 2 * n; ++i) {
    const double h = plane.distance(pose1.toWorld(vertices[i]));
    if (h < lowest) {
      lowest = h;
      e = i;
    }
  }
  const int k = e % n;                  // E's polygon vertex
  const int facet = e - k;              // 0 (bottom) or n (top)
  const int a = e < n ? e + n : e - n;  // A: the other end of E's lateral edge

  // The two lateral faces containing EA lie on polygon edges (k - 1, k) and (k, k + 1).
  // EABF is the one whose outward normal is closest to -n2 (most negative dot with the
  // plane normal); on a tie, edge (k, k + 1).
  const int previous = (k + n - 1) % n;
  const Vec3 normalNext = pose1.toWorldDirection(lateralOutwardNormal(prism1.polygon(), k));
  const Vec3 normalPrevious =
      pose1.toWorldDirection(lateralOutwardNormal(prism1.polygon(), previous));
  const bool usePrevious = normalPrevious.dot(plane.normal) < normalNext.dot(plane.normal);
  const int f = facet + (usePrevious ? previous : (k + 1) % n);  // F: on E's facet
  const Vec3& outward = usePrevious ? normalPrevious : normalNext;

  // The cuboid: EA along the extrusion axis (length t1), EF along the polygon edge, EI into
  // the platelet by the mean edge length L. Edges from body-frame differences, so that an
  // edge parallel to the plane in the body frame has an exactly zero rate.
  Parallelepiped box;
  box.corner = pose1.toWorld(vertices[e]);
  box.edge1 = pose1.toWorldDirection(vertices[a] - vertices[e]);
  box.edge2 = pose1.toWorldDirection(vertices[f] - vertices[e]);
  box.edge3 = -prism1.polygon().meanEdgeLength() * outward;
  return box;
}

namespace {

// The box seen from the plane: every rate made >= 0 by reflecting its direction (so that the
// corner of the reflected box is its lowest point), the steepest direction first.
struct PreparedBox {
  double volume = 0;  // |det(e1, e2, e3)| [nm^3]
  double h0 = 0;      // the lowest point's separation, shifted and floored [nm]
  std::array<int, kDirections> order = {0, 1, 2};
  std::array<double, kDirections> sortedRate{};
  std::array<bool, kDirections> reflected{};
};

PreparedBox prepareBox(const Parallelepiped& box, const SlabPlane& plane, double shift) {
  const std::array<Vec3, kDirections> edges = {box.edge1, box.edge2, box.edge3};
  PreparedBox b;
  b.volume = std::abs(box.edge1.dot(box.edge2.cross(box.edge3)));
  std::array<double, kDirections> rate{};
  b.h0 = plane.distance(box.corner) + shift;
  for (int i = 0; i < kDirections; ++i) {
    const double p = plane.normal.dot(edges[i]);
    b.reflected[i] = p < 0;
    rate[i] = std::abs(p);
    if (b.reflected[i]) b.h0 += p;
  }
  if (!(b.h0 >= kMinSeparation)) b.h0 = kMinSeparation;  // see kMinSeparation (also catches NaN)
  std::stable_sort(b.order.begin(), b.order.end(), [&](int i, int j) { return rate[i] > rate[j]; });
  for (int s = 0; s < kDirections; ++s) b.sortedRate[s] = rate[b.order[s]];
  return b;
}

}  // namespace

Wrench parallelepipedAttraction(const Parallelepiped& box, const SlabPlane& plane,
                                const VanDerWaalsSlabLadder& ladder, double shift) {
  const std::array<Vec3, kDirections> edges = {box.edge1, box.edge2, box.edge3};
  Wrench out;
  out.reference = box.corner;
  const PreparedBox b = prepareBox(box, plane, shift);
  if (!(b.volume > 0)) return out;

  const BoxMoments m = boxMoments(ladder, 0, b.h0, b.sortedRate, 0, true);
  Vec3 firstMoment = Vec3::Zero();  // int (r - corner) f da db dc [pN/nm^2]
  for (int s = 0; s < kDirections; ++s) {
    const int i = b.order[s];
    const double weighted = b.reflected[i] ? m[0] - m[1 + s] : m[1 + s];  // int u_i f
    firstMoment += weighted * edges[i];
  }
  out.force = -(b.volume * m[0]) * plane.normal;
  out.moment = plane.normal.cross(b.volume * firstMoment);
  return out;
}

double parallelepipedEnergy(const Parallelepiped& box, const SlabPlane& plane,
                            const VanDerWaalsSlabLadder& ladder, double shift) {
  const PreparedBox b = prepareBox(box, plane, shift);
  if (!(b.volume > 0)) return 0.0;
  return -b.volume * boxMoments(ladder, 1, b.h0, b.sortedRate, 0, false)[0];
}

double cuboidFootprintFraction(const Parallelepiped& box, const geometry::Prism& prism2,
                               const Pose& pose2) {
  // Work in platelet 2's body frame, where its facets are z = +-t2/2 and the orthogonal
  // projection on them drops z.
  const Quat toBody = pose2.orientation.conjugate();
  auto project = [&](const Vec3& world) {
    const Vec3 b = toBody * (world - pose2.position);
    return Vec2(b.x(), b.y());
  };
  geometry::SmallPolygon face;
  face.push(project(box.corner));
  face.push(project(box.corner + box.edge1));
  face.push(project(box.corner + box.edge1 + box.edge2));
  face.push(project(box.corner + box.edge2));
  // The usual case (every configuration of the paper's figures): all four corners over the
  // facet. A convex polygon contains the convex hull of any points inside it, so the whole
  // face is over the facet and the fraction is exactly 1; no clipping needed.
  const std::vector<Vec2>& rim = prism2.polygon().vertices();  // counter-clockwise
  bool allInside = true;
  for (int k = 0; k < face.size && allInside; ++k) {
    const Vec2& q = face[k];
    for (std::size_t i = 0; i < rim.size(); ++i) {
      const Vec2& a = rim[i];
      const Vec2& b = rim[i + 1 < rim.size() ? i + 1 : 0];
      if ((b.x() - a.x()) * (q.y() - a.y()) - (b.y() - a.y()) * (q.x() - a.x()) < 0) {
        allInside = false;
        break;
      }
    }
  }
  if (allInside) return 1.0;
  geometry::makeCounterClockwise(face);
  const double faceArea = geometry::area(face);
  const double scale = box.edge1.norm() * box.edge2.norm();
  if (!(faceArea > 1e-12 * scale)) return 1.0;

  geometry::SmallPolygon facet;
  for (const Vec2& v : prism2.polygon().vertices()) facet.push(v);
  geometry::makeCounterClockwise(facet);
  geometry::SmallPolygon inside;
  geometry::intersectConvex(face, facet, inside);
  if (inside.empty()) return 0.0;
  return std::clamp(geometry::area(inside) / faceArea, 0.0, 1.0);
}

Wrench vanDerWaalsCuboid(const geometry::Prism& prism1, const Pose& pose1, const SlabPlane& plane,
                         const VanDerWaalsSlabLadder& ladder, double shift) {
  return parallelepipedAttraction(edgeToFaceCuboid(prism1, pose1, plane), plane, ladder, shift);
}

}  // namespace claydem::physics
