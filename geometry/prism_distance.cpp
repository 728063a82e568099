// Certified GJK for two right prisms (see prism_distance.hpp).
//
// Frame: all work happens in body 2's frame, where prism 2 is axis-aligned and centred at
// the origin and prism 1 is placed by x = R x_body1 + p, R = q2^-1 q1, p = q2^-1 (c1 - c2).
// Coordinates then stay of the order of the platelet size (~1e3 nm) however far the pair
// sits from the world origin, so rounding is ~1e-13 nm.
//
// GJK on the Minkowski difference M = A - B (A = prism 1, B = prism 2): the distance is
// min |x| over M and the minimiser v = a - b points from body 2 towards body 1. Each
// iteration queries the support point w of M in direction -v (the point of M lowest along
// v), which gives the two bounds
//   lower = (v.w) / |v|  <=  distance  <=  |v| = upper,
// the lower one because all of M lies on the far side of the plane through w normal to v,
// the upper one because v is a convex combination of points of M. Iteration stops when the
// bounds meet (to kConverged), when the new support point is already in the simplex, or
// when |v| stops decreasing; the answer is accepted only if the bounds then agree to
// kPrismDistanceAccuracy. M has at most (2 n1)(2 n2) vertices, so in exact arithmetic
// GJK ends after finitely many steps with the exact distance (typically 4-9 supports for
// octagonal prisms, about 1 when warm-started from the previous simplex).
//
// Sub-simplex search (closest point of the simplex hull to the origin), by barycentric
// signs: for a segment, triangle or tetrahedron the origin's projection onto its affine
// hull has barycentric coordinates; if all are >= 0 that projection is the answer,
// otherwise the answer lies on a lower face that the projection is outside of (opposite a
// negative coordinate), and those faces are searched recursively, keeping the closest.
// Degenerate faces (coincident or collinear points, coplanar tetrahedra, which exactly
// parallel and congruent prisms produce a lot of) are replaced by their lower faces (for a
// coplanar tetrahedron, the three triangles through the newest point: the old triangle
// held no point closer than v).
// v is always formed as sum(lambda_i w_i) with lambda >= 0 and sum 1, so it is a genuine
// point of M and |v| a genuine upper bound whatever the rounding; a step that does not
// decrease |v| ends the iteration.
//
// Warm start: the final simplex is stored as prism vertex ids (PrismGjkCache); the next
// query rebuilds those points of M at the new poses and starts from their closest point.
//
// Closest points: a = sum lambda_i a_i and b = sum lambda_i b_i over the prism vertices
// a_i, b_i behind the final simplex points, so a lies on prism 1, b on prism 2 and a - b = v.
#include "geometry/prism_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace claydem::geometry {
namespace {

constexpr int kMaxIterations = 64;
// Bounds closer than this stop the iteration [nm]. Rounding keeps the bounds ~1e-10 nm
// apart at best for platelet-sized coordinates (see kPrismDistanceAccuracy), so a
// tighter value would only buy one more, fruitless, iteration per query.
constexpr double kConverged = 1e-9;
// Squared sine below which an edge, triangle or tetrahedron counts as degenerate.
constexpr double kDegenerate2 = 1e-28;

// The support data of one prism, in its own body frame.
struct PrismSupportData {
  const Vec2* polygon;  // body-frame polygon vertices, counter-clockwise [nm]
  int n;                // polygon vertex count
  double half;          // t / 2 [nm]

  // Vertex id -> body-frame vertex, ids as in Prism::vertices() (bottom facet 0..n-1,
  // top facet n..2n-1).
  Vec3 vertex(int id) const {
    const Vec2& p = polygon[id % n];
    return Vec3(p.x(), p.y(), id < n ? -half : half);
  }

  // Support vertex id in body-frame direction d: the polygon's support vertex for
  // (d_x, d_y) (first one on ties), on the facet z = +t/2 if d_z >= 0, else -t/2.
  int support(const Vec3& d) const {
    int best = 0;
    double bestDot = polygon[0].x() * d.x() + polygon[0].y() * d.y();
    for (int i = 1; i < n; ++i) {  // select, not branch: the winner is unpredictable
      const double s = polygon[i].x() * d.x() + polygon[i].y() * d.y();
      const bool better = s > bestDot;
      best = better ? i : best;
      bestDot = better ? s : bestDot;
    }
    return d.z() >= 0 ? best + n : best;
  }
};

// The simplex: up to 4 points w of the Minkowski difference, each with the ids of the
// prism vertices it came from, and barycentric weights of the current closest point.
struct Simplex {
  std::array<Vec3, 4> w;
  std::array<int, 4> idA{};
  std::array<int, 4> idB{};
  std::array<double, 4> lambda{};
  int size = 0;

  bool contains(int a, int b) const {
    for (int i = 0; i < size; ++i) {
      if (idA[i] == a && idB[i] == b) return true;
    }
    return false;
  }
};

// A candidate closest point: a face of the simplex (vertex indices), the weights, the
// point v = sum lambda_i w_i and |v|^2.
struct Face {
  int size = 0;
  std::array<int, 4> idx{};
  std::array<double, 4> lambda{};
  Vec3 v = Vec3::Zero();
  double vv = std::numeric_limits<double>::infinity();
};

Face vertexFace(const Simplex& s, int i) {
  Face f;
  f.size = 1;
  f.idx[0] = i;
  f.lambda[0] = 1;
  f.v = s.w[i];
  f.vv = f.v.squaredNorm();
  return f;
}

void keepCloser(Face& best, const Face& f) {
  if (f.vv < best.vv) best = f;
}

// Closest point to the origin on segment (w_i, w_j).
Face closestOnEdge(const Simplex& s, int i, int j) {
  const Vec3& wi = s.w[i];
  const Vec3 e = s.w[j] - wi;
  const double ee = e.squaredNorm();
  if (!(ee > kDegenerate2 * std::max(wi.squaredNorm(), s.w[j].squaredNorm()))) {
    Face f = vertexFace(s, i);  // coincident points
    keepCloser(f, vertexFace(s, j));
    return f;
  }
  const double t = -wi.dot(e) / ee;  // the origin projects to w_i + t e
  if (t <= 0) return vertexFace(s, i);
  if (t >= 1) return vertexFace(s, j);
  Face f;
  f.size = 2;
  f.idx = {i, j, 0, 0};
  f.lambda = {1 - t, t, 0, 0};
  f.v = (1 - t) * wi + t * s.w[j];
  f.vv = f.v.squaredNorm();
  return f;
}

// Closest point to the origin on triangle (w_i, w_j, w_k). The origin's projection onto
// the plane has barycentric coordinates from cross products with the normal
// n = e1 x e2 (e1 = w_j - w_i, e2 = w_k - w_i); if one is negative the closest point lies
// on an edge the projection is outside of (the edge opposite that vertex).
Face closestOnTriangle(const Simplex& s, int i, int j, int k) {
  const Vec3& wi = s.w[i];
  const Vec3 e1 = s.w[j] - wi;
  const Vec3 e2 = s.w[k] - wi;
  const Vec3 n = e1.cross(e2);
  const double nn = n.squaredNorm();
  if (!(nn > kDegenerate2 * e1.squaredNorm() * e2.squaredNorm())) {  // collinear
    Face f = closestOnEdge(s, i, j);
    keepCloser(f, closestOnEdge(s, i, k));
    keepCloser(f, closestOnEdge(s, j, k));
    return f;
  }
  const Vec3 q = -wi;  // the origin relative to w_i
  const double lj = q.cross(e2).dot(n) / nn;
  const double lk = e1.cross(q).dot(n) / nn;
  const double li = 1 - lj - lk;
  if (li >= 0 && lj >= 0 && lk >= 0) {
    Face f;
    f.size = 3;
    f.idx = {i, j, k, 0};
    f.lambda = {li, lj, lk, 0};
    f.v = li * wi + lj * s.w[j] + lk * s.w[k];
    f.vv = f.v.squaredNorm();
    return f;
  }
  Face f;
  if (li < 0) keepCloser(f, closestOnEdge(s, j, k));
  if (lj < 0) keepCloser(f, closestOnEdge(s, i, k));
  if (lk < 0) keepCloser(f, closestOnEdge(s, i, j));
  return f;
}

// Closest point to the origin on tetrahedron (w_0..w_3), w_3 the newest point. Barycentric
// coordinates of the origin by signed volumes; all >= 0 means the origin is inside
// (overlap, reported as a face with v = 0). Otherwise the closest point lies on a face the
// origin is outside of. A flat tetrahedron (coplanar points, common on the large planar
// faces of parallel platelets) is searched over the three faces containing w_3.
Face closestOnTetrahedron(const Simplex& s) {
  const Vec3& w0 = s.w[0];
  const Vec3 e1 = s.w[1] - w0;
  const Vec3 e2 = s.w[2] - w0;
  const Vec3 e3 = s.w[3] - w0;
  const Vec3 c23 = e2.cross(e3);
  const double vol = e1.dot(c23);
  Face f;
  if (!(vol * vol > kDegenerate2 * e1.squaredNorm() * e2.squaredNorm() * e3.squaredNorm())) {
    keepCloser(f, closestOnTriangle(s, 0, 1, 3));
    keepCloser(f, closestOnTriangle(s, 0, 2, 3));
    keepCloser(f, closestOnTriangle(s, 1, 2, 3));
    return f;
  }
  const Vec3 q = -w0;
  const double l1 = q.dot(c23) / vol;
  const double l2 = e1.dot(q.cross(e3)) / vol;
  const double l3 = e1.dot(e2.cross(q)) / vol;
  const double l0 = 1 - l1 - l2 - l3;
  if (l0 >= 0 && l1 >= 0 && l2 >= 0 && l3 >= 0) {
    f.size = 4;
    f.idx = {0, 1, 2, 3};
    f.lambda = {l0, l1, l2, l3};
    f.v = Vec3::Zero();
    f.vv = 0;
    return f;
  }
  if (l0 < 0) keepCloser(f, closestOnTriangle(s, 1, 2, 3));
  if (l1 < 0) keepCloser(f, closestOnTriangle(s, 0, 2, 3));
  if (l2 < 0) keepCloser(f, closestOnTriangle(s, 0, 1, 3));
  if (l3 < 0) keepCloser(f, closestOnTriangle(s, 0, 1, 2));
  return f;
}

Face closestOnSimplex(const Simplex& s) {
  switch (s.size) {
    case 1:
      return vertexFace(s, 0);
    case 2:
      return closestOnEdge(s, 0, 1);
    case 3:
      return closestOnTriangle(s, 0, 1, 2);
    default:
      return closestOnTetrahedron(s);
  }
}

// The simplex reduced to the vertices of face f (in their original order, so the newest
// point stays last), with f's weights.
Simplex reduced(const Simplex& s, const Face& f) {
  std::array<int, 4> order = f.idx;
  std::array<double, 4> lambda = f.lambda;
  for (int a = 1; a < f.size; ++a) {  // insertion sort of <= 4 indices
    for (int b = a; b > 0 && order[b - 1] > order[b]; --b) {
      std::swap(order[b - 1], order[b]);
      std::swap(lambda[b - 1], lambda[b]);
    }
  }
  Simplex r;
  r.size = f.size;
  for (int i = 0; i < f.size; ++i) {
    r.w[i] = s.w[order[i]];
    r.idA[i] = s.idA[order[i]];
    r.idB[i] = s.idB[order[i]];
    r.lambda[i] = lambda[i];
  }
  return r;
}

}  // namespace

PrismGjkResult prismGjk(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                        const Pose& pose2, PrismGjkCache* cache) {
  PrismGjkResult result;
  PrismGjkCache seed;
  if (cache != nullptr) {
    seed = *cache;
    cache->count = 0;  // refilled on success
  }

  // Relative placement of prism 1 in body 2's frame (file comment).
  const Quat q2 = pose2.orientation.normalized();
  const Quat q2inv = q2.conjugate();
  const Mat3 rot = (q2inv * pose1.orientation).normalized().toRotationMatrix();
  const Mat3 rotT = rot.transpose();
  const Vec3 shift = q2inv * (pose1.position - pose2.position);
  if (!rot.allFinite() || !shift.allFinite()) return result;  // kNotConverged

  const PrismSupportData a{prism1.polygon().vertices().data(), prism1.polygon().size(),
                           prism1.halfThickness()};
  const PrismSupportData b{prism2.polygon().vertices().data(), prism2.polygon().size(),
                           prism2.halfThickness()};
  auto point = [&](int ia, int ib) -> Vec3 {  // the point a_ia - b_ib of M
    return (rot * a.vertex(ia) + shift) - b.vertex(ib);
  };

  // Initial simplex: the cached closest features if they fit these prisms, else the
  // point of M lowest along the centroid offset.
  Simplex simplex;
  Vec3 v;
  bool seeded = false;
  if (seed.count > 0 && seed.count <= 3) {
    seeded = true;
    for (int i = 0; i < seed.count; ++i) {
      const int ia = seed.idA[i], ib = seed.idB[i];
      if (ia < 0 || ia >= 2 * a.n || ib < 0 || ib >= 2 * b.n) seeded = false;
    }
    if (seeded) {
      for (int i = 0; i < seed.count; ++i) {
        simplex.idA[i] = seed.idA[i];
        simplex.idB[i] = seed.idB[i];
        simplex.w[i] = point(seed.idA[i], seed.idB[i]);
      }
      simplex.size = seed.count;
      const Face f = closestOnSimplex(simplex);
      seeded = f.size > 0;
      if (seeded) {
        simplex = reduced(simplex, f);
        v = f.v;
      }
    }
  }
  if (!seeded) {
    const Vec3 guess = shift.squaredNorm() > 0 ? shift : Vec3::UnitZ();
    ++result.iterations;
    simplex.idA[0] = a.support(rotT * -guess);
    simplex.idB[0] = b.support(guess);
    simplex.w[0] = point(simplex.idA[0], simplex.idB[0]);
    simplex.lambda[0] = 1;
    simplex.size = 1;
    v = simplex.w[0];
  }

  // GJK loop. The bounds are compared without square roots: with g = |v|^2 - v.w,
  // upper - lower = g / |v|, so "upper - lower <= tol" is g <= 0 or g^2 <= tol^2 |v|^2.
  constexpr double kTouch2 = kPrismTouchDistance * kPrismTouchDistance;
  constexpr double kConverged2 = kConverged * kConverged;
  double vv = v.squaredNorm();
  double bestVw = -std::numeric_limits<double>::infinity();  // v.w of the last support
  bool haveBound = false;                                    // bestVw belongs to the current v
  for (int iter = 0; iter < kMaxIterations; ++iter) {
    if (vv <= kTouch2) {
      result.status = PrismGjkStatus::kTouching;
      return result;
    }
    ++result.iterations;
    const int ia = a.support(rotT * -v);
    const int ib = b.support(v);
    const Vec3 w = point(ia, ib);
    bestVw = v.dot(w);
    haveBound = true;
    const double gap = vv - bestVw;
    if (gap <= 0 || gap * gap <= kConverged2 * vv) break;
    if (simplex.contains(ia, ib)) break;  // no new support point: cannot improve

    // Append w (the newest point goes last) and find the closest point of the new hull.
    const int old = simplex.size;
    simplex.w[old] = w;
    simplex.idA[old] = ia;
    simplex.idB[old] = ib;
    simplex.size = old + 1;
    const Face f = closestOnSimplex(simplex);
    if (f.size > 0 && f.vv <= kTouch2) {  // the origin is in the hull: overlap or contact
      result.status = PrismGjkStatus::kTouching;
      return result;
    }
    if (f.size == 0 || f.vv >= vv) {  // nothing feasible, or no progress (rounding):
      simplex.size = old;             // keep the current answer
      break;
    }
    simplex = reduced(simplex, f);
    v = f.v;
    vv = f.vv;
    haveBound = false;
  }
  if (!haveBound) {  // iteration limit reached right after an update: bound the final v
    ++result.iterations;
    bestVw = v.dot(point(a.support(rotT * -v), b.support(v)));
  }

  const double upper = std::sqrt(vv);
  const double lower = bestVw / upper;
  result.lowerBound = lower;
  if (!(upper - lower <= kPrismDistanceAccuracy)) return result;  // kNotConverged
  if (!(lower > kPrismTouchDistance)) {
    result.status = PrismGjkStatus::kTouching;
    return result;
  }

  // Closest points: the same weights on the prism vertices the simplex points came from.
  Vec3 pa = Vec3::Zero();
  Vec3 pb = Vec3::Zero();
  for (int i = 0; i < simplex.size; ++i) {
    pa += simplex.lambda[i] * a.vertex(simplex.idA[i]);
    pb += simplex.lambda[i] * b.vertex(simplex.idB[i]);
  }
  pa = rot * pa + shift;
  result.points.distance = upper;
  result.points.normal = q2 * (v / upper);
  result.points.pointOn1 = pose2.position + q2 * pa;
  result.points.pointOn2 = pose2.position + q2 * pb;
  result.points.valid = true;
  result.status = PrismGjkStatus::kSeparated;
  if (cache != nullptr) {
    cache->count = simplex.size;
    for (int i = 0; i < simplex.size; ++i) {
      cache->idA[i] = static_cast<std::int16_t>(simplex.idA[i]);
      cache->idB[i] = static_cast<std::int16_t>(simplex.idB[i]);
    }
  }
  return result;
}

namespace {

// Squared sine below which two unit edge directions count as parallel (no axis from them).
constexpr double kParallelEdges2 = 1e-24;

// min and max of (dx, dy) . p over a polygon's vertices p.
void polygonRange(const Vec2* polygon, int n, double dx, double dy, double& lo, double& hi) {
  lo = hi = polygon[0].x() * dx + polygon[0].y() * dy;
  for (int i = 1; i < n; ++i) {
    const double s = polygon[i].x() * dx + polygon[i].y() * dy;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
}

// Distance from the origin (the polygon's centroid, inside it) to the nearest edge line of a
// counter-clockwise polygon.
double inradius(const Vec2* polygon, int n) {
  double r = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const Vec2& p = polygon[k];
    const Vec2 e = polygon[k + 1 < n ? k + 1 : 0] - p;
    r = std::min(r, (e.y() * p.x() - e.x() * p.y()) / e.norm());  // > 0: origin to the left
  }
  return std::max(r, 0.0);
}

}  // namespace

ClosestPoints prismSeparatingAxis(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                                  const Pose& pose2) {
  // In body 2's frame, as prismGjk: prism 2 axis-aligned at the origin, prism 1 placed by
  // x = rot x_body1 + shift, so that coordinates stay of the platelet size.
  ClosestPoints out;
  const Quat q2 = pose2.orientation.normalized();
  const Quat q2inv = q2.conjugate();
  const Mat3 rot = (q2inv * pose1.orientation).normalized().toRotationMatrix();
  const Mat3 rotT = rot.transpose();
  const Vec3 shift = q2inv * (pose1.position - pose2.position);
  if (!rot.allFinite() || !shift.allFinite()) return out;  // valid = false

  const Vec2* poly1 = prism1.polygon().vertices().data();
  const Vec2* poly2 = prism2.polygon().vertices().data();
  const int n1 = prism1.polygon().size(), n2 = prism2.polygon().size();
  const double half1 = prism1.halfThickness(), half2 = prism2.halfThickness();

  // The signed separation along a unit axis is the larger of body 1 above body 2 along it and
  // below: min_1 - max_2 along +axis or along -axis. Its largest value over the axes below is
  // the separation of the two convex polytopes if they are apart (a lower bound on their
  // distance) and minus their penetration depth if they overlap (SAT: the minimum
  // translation is along a face normal of either or the cross product of an edge of each).
  double best = -std::numeric_limits<double>::infinity();
  Vec3 bestAxis = Vec3::UnitZ();
  double bestMin1 = 0, bestMax2 = 0;  // along bestAxis, oriented from body 2 towards body 1
  // Pruning: each polygon contains the disc of radius r about its centroid (the body
  // origin) that touches its nearest edge, so along a unit axis a prism reaches at least
  // w = r |a_xy| + (t/2) |a_z| (body-frame components) to either side of its centroid, and
  // the separation is at most |a . shift| - w1 - w2. An axis whose bound cannot beat the best
  // so far would not have replaced it (the comparison is strict), so skipping it changes
  // nothing, not even the rounding; for thin platelets it skips almost every axis that is
  // not close to both normals.
  const double inner1 = inradius(poly1, n1), inner2 = inradius(poly2, n2);
  auto test = [&](const Vec3& axis) {
    const Vec3 a1 = rotT * axis;  // the axis in body 1's frame
    const double centre1 = axis.dot(shift);
    const double extrusion1 = std::abs(a1.z()) * half1, extrusion2 = std::abs(axis.z()) * half2;
    const double reach = inner1 * std::sqrt(a1.x() * a1.x() + a1.y() * a1.y()) + extrusion1 +
                         inner2 * std::sqrt(axis.x() * axis.x() + axis.y() * axis.y()) + extrusion2;
    if (std::abs(centre1) - reach <= best) return;
    double lo1 = 0, hi1 = 0, lo2 = 0, hi2 = 0;
    polygonRange(poly1, n1, a1.x(), a1.y(), lo1, hi1);
    polygonRange(poly2, n2, axis.x(), axis.y(), lo2, hi2);
    lo1 += centre1 - extrusion1;
    hi1 += centre1 + extrusion1;
    lo2 -= extrusion2;
    hi2 += extrusion2;
    const double above = lo1 - hi2, below = lo2 - hi1;
    if (above >= below) {
      if (above > best) {
        best = above;
        bestAxis = axis;
        bestMin1 = lo1;
        bestMax2 = hi2;
      }
    } else if (below > best) {
      best = below;
      bestAxis = -axis;
      bestMin1 = -hi1;
      bestMax2 = -lo2;
    }
  };
  // Unit edge directions: each prism's extrusion axis, then its polygon's edges (a lateral
  // face's normal is its edge direction turned by 90 degrees about the extrusion axis).
  thread_local std::vector<Vec3> edges1, edges2;
  auto edgeDirections = [](const Vec2* polygon, int n, const Mat3& r, std::vector<Vec3>& edges) {
    edges.clear();
    edges.push_back(r.col(2));
    for (int k = 0; k < n; ++k) {
      const Vec2 e = (polygon[k + 1 < n ? k + 1 : 0] - polygon[k]).normalized();
      edges.push_back(r * Vec3(e.x(), e.y(), 0.0));
    }
  };
  edgeDirections(poly1, n1, rot, edges1);
  edgeDirections(poly2, n2, Mat3::Identity(), edges2);
  // Face normals first (the facets before the lateral faces), then the edge-edge axes.
  for (const std::vector<Vec3>* edges : {&edges2, &edges1}) {
    const Vec3& axisZ = edges->front();
    test(axisZ);
    for (std::size_t k = 1; k < edges->size(); ++k) test((*edges)[k].cross(axisZ));
  }
  for (const Vec3& a : edges1) {
    for (const Vec3& b : edges2) {
      const Vec3 c = a.cross(b);
      const double c2 = c.squaredNorm();
      if (c2 > kParallelEdges2) test(c / std::sqrt(c2));
    }
  }
  if (!std::isfinite(best)) return out;

  // Witness points on the contact: the centroids of each prism's support feature along the
  // axis (the vertices within a round-off band of the extreme: a vertex, an edge or a face),
  // moved to a common lateral position (their mean), so that pointOn1 - pointOn2 =
  // distance * normal exactly as for GJK/EPA. Single extreme vertices would do for the
  // distance but not for the contact point: on parallel faces they can be a platelet's
  // width apart.
  const Vec3& n = bestAxis;
  const double band = 1e-9 * (1.0 + std::abs(bestMin1) + std::abs(bestMax2));
  auto featureCentroid = [&](const Vec2* polygon, int count, double half, const Mat3& r,
                             const Vec3& offset, double extreme) {
    Vec3 sum = Vec3::Zero();
    int found = 0;
    for (int k = 0; k < count; ++k) {
      for (const double z : {-half, half}) {
        const Vec3 x = r * Vec3(polygon[k].x(), polygon[k].y(), z) + offset;
        if (std::abs(n.dot(x) - extreme) <= band) {
          sum += x;
          ++found;
        }
      }
    }
    return Vec3(sum / std::max(found, 1));
  };
  const Vec3 mean =
      0.5 * (featureCentroid(poly1, n1, half1, rot, shift, bestMin1) +
             featureCentroid(poly2, n2, half2, Mat3::Identity(), Vec3::Zero(), bestMax2));
  const Vec3 lateral = mean - n.dot(mean) * n;
  out.distance = best;
  out.normal = q2 * n;
  out.pointOn1 = pose2.position + q2 * (lateral + bestMin1 * n);
  out.pointOn2 = pose2.position + q2 * (lateral + bestMax2 * n);
  out.valid = true;
  return out;
}

namespace {

// The answer for a pair the prism GJK did not separate (`status`): the separating axes for
// touching or overlapping prisms, Bullet's GJK/EPA (`bullet()`) if the GJK did not certify
// or the axes cannot answer (non-finite poses), and the axes again if Bullet fails too.
template <class Bullet>
ClosestPoints unseparatedPoints(PrismGjkStatus status, const Prism& prism1, const Pose& pose1,
                                const Prism& prism2, const Pose& pose2, Bullet&& bullet) {
  if (status == PrismGjkStatus::kTouching) {
    // The exact penetration depth, about a third of Bullet's EPA's cost (docs/PERFORMANCE.md).
    const ClosestPoints sat = prismSeparatingAxis(prism1, pose1, prism2, pose2);
    if (sat.valid) return sat;
  }
  ClosestPoints c = bullet();
  if (!c.valid) c = prismSeparatingAxis(prism1, pose1, prism2, pose2);
  return c;
}

}  // namespace

ClosestPoints prismClosestPoints(const ConvexHull& hull1, const Pose& pose1,
                                 const ConvexHull& hull2, const Pose& pose2, PrismGjkCache* cache) {
  const PrismGjkResult r = prismGjk(hull1.prism(), pose1, hull2.prism(), pose2, cache);
  if (r.status == PrismGjkStatus::kSeparated) return r.points;
  return unseparatedPoints(r.status, hull1.prism(), pose1, hull2.prism(), pose2,
                           [&] { return closestPoints(hull1, pose1, hull2, pose2); });
}

ClosestPoints prismOverlapPoints(const ConvexHull& hull1, const Pose& pose1,
                                 const ConvexHull& hull2, const Pose& pose2, PrismGjkCache* cache) {
  if (cache != nullptr) cache->count = 0;  // what prismGjk leaves unless it separates them
  return unseparatedPoints(PrismGjkStatus::kTouching, hull1.prism(), pose1, hull2.prism(), pose2,
                           [&] { return closestPoints(hull1, pose1, hull2, pose2); });
}

ClosestPoints prismClosestPoints(const Prism& prism1, const Pose& pose1, const Prism& prism2,
                                 const Pose& pose2, PrismGjkCache* cache) {
  const PrismGjkResult r = prismGjk(prism1, pose1, prism2, pose2, cache);
  if (r.status == PrismGjkStatus::kSeparated) return r.points;
  return unseparatedPoints(r.status, prism1, pose1, prism2, pose2, [&] {
    const ConvexHull hull1(prism1);
    const ConvexHull hull2(prism2);
    return closestPoints(hull1, pose1, hull2, pose2);
  });
}

}  // namespace claydem::geometry
