#include "geometry/contact_region.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace claydem::geometry {
namespace {

// A convex polyhedron as its faces, each a polygon counter-clockwise seen from outside.
// The arrays only grow (allocation free once warm); the counts say how much is in use.
struct Polyhedron {
  std::vector<Vec3> points;  // the faces' vertices, face after face
  std::vector<int> start;    // face f is points[start[f] .. start[f + 1])
  int pointCount = 0, faceCount = 0;

  // Room for `morePoints` more points and `moreFaces` more faces.
  void reserve(int morePoints, int moreFaces) {
    const std::size_t p = static_cast<std::size_t>(pointCount + morePoints);
    const std::size_t f = static_cast<std::size_t>(faceCount + moreFaces + 1);
    if (points.size() < p) points.resize(2 * p);
    if (start.size() < f) start.resize(2 * f);
  }
  void clear() {
    pointCount = faceCount = 0;
    if (start.empty()) start.resize(16);
    start[0] = 0;
  }
  void push(const Vec3& x) { points[static_cast<std::size_t>(pointCount++)] = x; }
  void closeFace() { start[static_cast<std::size_t>(++faceCount)] = pointCount; }
  // Drops the points pushed since the last closed face.
  void dropOpenFace() { pointCount = start[static_cast<std::size_t>(faceCount)]; }
  int openFaceSize() const { return pointCount - start[static_cast<std::size_t>(faceCount)]; }
  const Vec3& operator[](int k) const { return points[static_cast<std::size_t>(k)]; }
  int first(int f) const { return start[static_cast<std::size_t>(f)]; }
  int last(int f) const { return start[static_cast<std::size_t>(f) + 1]; }
};

struct HalfSpace {
  Vec3 normal;    // unit, outward
  double offset;  // the half-space is normal . x <= offset
};

struct Scratch {
  Polyhedron current, next;
  Vec3 lower, upper;  // a box around `current`
  std::vector<Vec2> polygon;
  std::vector<HalfSpace> halfSpaces;
  std::vector<Vec3> cap;
  std::vector<std::pair<double, int>> order;
  std::vector<double> side;
};

// A monotonic stand-in for atan2(y, x) in [-2, 2): orders points by angle without
// trigonometry.
double pseudoAngle(double y, double x) {
  const double r = y / (std::abs(x) + std::abs(y));  // in [-1, 1]
  return x >= 0 ? r : (y >= 0 ? 2.0 - r : -2.0 - r);
}

Vec2 outwardNormal(const Vec2& from, const Vec2& to) {
  const Vec2 e = to - from;
  return Vec2(e.y(), -e.x()) / e.norm();  // counter-clockwise polygon: outward is to the right
}

// The polygon with every edge moved out by `by` along its normal: vertex i goes to the
// intersection of its two edges' moved lines, v + by (n_prev + n_next) / (1 + n_prev . n_next).
void inflatePolygon(const ConvexPolygon& polygon, double by, std::vector<Vec2>& out) {
  const std::vector<Vec2>& v = polygon.vertices();
  const int n = polygon.size();
  out.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec2& prev = v[static_cast<std::size_t>((i + n - 1) % n)];
    const Vec2& here = v[static_cast<std::size_t>(i)];
    const Vec2& next = v[static_cast<std::size_t>((i + 1) % n)];
    const Vec2 a = outwardNormal(prev, here), b = outwardNormal(here, next);
    out[static_cast<std::size_t>(i)] = here + by * (a + b) / (1.0 + a.dot(b));
  }
}

// The inflated prism in its own body frame: bottom facet, top facet, then the lateral faces.
void buildInflatedPrism(const Prism& prism, double by, Scratch& s) {
  inflatePolygon(prism.polygon(), by, s.polygon);
  const double h = 0.5 * prism.thickness() + by;
  const int n = static_cast<int>(s.polygon.size());
  Polyhedron& p = s.current;
  p.clear();
  p.reserve(6 * n, n + 2);
  auto at = [&](int i, double z) {
    const Vec2& q = s.polygon[static_cast<std::size_t>((i % n + n) % n)];
    return Vec3(q.x(), q.y(), z);
  };
  for (int i = n - 1; i >= 0; --i) p.push(at(i, -h));  // seen from below
  p.closeFace();
  for (int i = 0; i < n; ++i) p.push(at(i, h));
  p.closeFace();
  for (int i = 0; i < n; ++i) {
    p.push(at(i, -h));
    p.push(at(i + 1, -h));
    p.push(at(i + 1, h));
    p.push(at(i, h));
    p.closeFace();
  }
  // The box of the inflated polygon and the facets.
  s.lower = Vec3::Constant(INFINITY);
  s.upper = Vec3::Constant(-INFINITY);
  for (const Vec2& q : s.polygon) {
    s.lower = s.lower.cwiseMin(Vec3(q.x(), q.y(), -h));
    s.upper = s.upper.cwiseMax(Vec3(q.x(), q.y(), h));
  }
}

// The inflated prism's half-spaces in another frame, where its body coordinates are
// x_b = rotation x + shift: n . x_b <= d becomes (rotation^T n) . x <= d - n . shift.
// The facets come first: they cut the most off a platelet lying on or against this one.
void inflatedHalfSpaces(const Prism& prism, double by, const Mat3& rotation, const Vec3& shift,
                        Scratch& s) {
  s.halfSpaces.clear();
  auto add = [&](const Vec3& n, double d) {
    s.halfSpaces.push_back({rotation.transpose() * n, d - n.dot(shift)});
  };
  const double h = 0.5 * prism.thickness() + by;
  add(Vec3::UnitZ(), h);
  add(-Vec3::UnitZ(), h);
  const std::vector<Vec2>& v = prism.polygon().vertices();
  const int n = prism.polygon().size();
  for (int i = 0; i < n; ++i) {
    const Vec2& here = v[static_cast<std::size_t>(i)];
    const Vec2 normal = outwardNormal(here, v[static_cast<std::size_t>((i + 1) % n)]);
    add(Vec3(normal.x(), normal.y(), 0.0), normal.dot(here) + by);
  }
}

enum class Clip { Unchanged, Cut, Empty };

// Sutherland-Hodgman on every face, then the cap: the crossing points, which lie on the
// plane, ordered by angle about their mean so that the cap is counter-clockwise seen from
// outside (along the half-space's normal).
Clip clipByHalfSpace(const HalfSpace& hs, Scratch& s) {
  // The whole box inside the half-space: nothing to cut (most of the other prism's lateral
  // faces once the region is a thin sliver).
  const Vec3 centre = 0.5 * (s.lower + s.upper), half = 0.5 * (s.upper - s.lower);
  if (hs.normal.dot(centre) + hs.normal.cwiseAbs().dot(half) <= hs.offset) return Clip::Unchanged;
  const Polyhedron& in = s.current;
  if (s.side.size() < in.points.size()) s.side.resize(in.points.size());
  double lowest = INFINITY, highest = -INFINITY;
  for (int k = 0; k < in.pointCount; ++k) {
    const double d = hs.normal.dot(in[k]) - hs.offset;
    s.side[static_cast<std::size_t>(k)] = d;
    lowest = std::min(lowest, d);
    highest = std::max(highest, d);
  }
  if (highest <= 0) return Clip::Unchanged;
  if (lowest > 0) return Clip::Empty;

  // A convex face clipped by a plane gains at most one point and gives at most two
  // crossings. Every crossing lies on an edge shared by two faces, which run along it in
  // opposite directions: only the face leaving the half-space there pushes it to the cap,
  // so the cap gets each crossing once (a face with a crossing keeps >= 3 points, so
  // none is lost with a dropped face).
  Polyhedron& out = s.next;
  out.clear();
  out.reserve(in.pointCount + 3 * in.faceCount, in.faceCount + 1);
  if (s.cap.size() < static_cast<std::size_t>(2 * in.faceCount))
    s.cap.resize(static_cast<std::size_t>(4 * in.faceCount));
  int caps = 0;
  s.lower = Vec3::Constant(INFINITY);
  s.upper = Vec3::Constant(-INFINITY);
  for (int f = 0; f < in.faceCount; ++f) {
    const int first = in.first(f), last = in.last(f);
    for (int k = first; k < last; ++k) {
      const int m = k + 1 < last ? k + 1 : first;
      const double sk = s.side[static_cast<std::size_t>(k)];
      const double sm = s.side[static_cast<std::size_t>(m)];
      if (sk <= 0) out.push(in[k]);
      if ((sk <= 0) != (sm <= 0)) {
        // From the inside end, so that the two faces sharing this edge (which run along it
        // in opposite directions) give bitwise the same point.
        const bool inside = sk <= 0;
        const Vec3& a = inside ? in[k] : in[m];
        const Vec3& b = inside ? in[m] : in[k];
        const double sa = inside ? sk : sm, sb = inside ? sm : sk;
        const Vec3 crossing = a + (b - a) * (sa / (sa - sb));
        out.push(crossing);
        if (inside) s.cap[static_cast<std::size_t>(caps++)] = crossing;
      }
    }
    if (out.openFaceSize() >= 3) {
      for (int k = out.first(out.faceCount); k < out.pointCount; ++k) {
        s.lower = s.lower.cwiseMin(out[k]);
        s.upper = s.upper.cwiseMax(out[k]);
      }
      out.closeFace();
    } else {
      out.dropOpenFace();
    }
  }
  if (caps >= 3) {
    Vec3 mean = Vec3::Zero();
    for (int k = 0; k < caps; ++k) mean += s.cap[static_cast<std::size_t>(k)];
    mean /= static_cast<double>(caps);
    const Vec3 u = hs.normal.unitOrthogonal();
    const Vec3 w = hs.normal.cross(u);
    s.order.clear();
    for (int k = 0; k < caps; ++k) {
      const Vec3 r = s.cap[static_cast<std::size_t>(k)] - mean;
      const double x = r.dot(u), y = r.dot(w);
      s.order.emplace_back(x == 0 && y == 0 ? 0.0 : pseudoAngle(y, x), k);
    }
    std::sort(s.order.begin(), s.order.end());
    for (const auto& [angle, k] : s.order) {
      const Vec3& c = s.cap[static_cast<std::size_t>(k)];
      if (out.openFaceSize() == 0 || out[out.pointCount - 1] != c) out.push(c);
    }
    if (out.openFaceSize() >= 3) {
      out.closeFace();
    } else {
      out.dropOpenFace();
    }
  }
  if (out.faceCount < 4) return Clip::Empty;
  std::swap(s.current, s.next);
  return Clip::Cut;
}

// Volume, centroid and covariance from tetrahedra between a reference point and a fan of
// every face. A tetrahedron (0, a, b, c) of volume V has int x dV = V (a + b + c) / 4 and
// int x x^T dV = V / 20 [a a^T + b b^T + c c^T + (a + b + c)(a + b + c)^T].
ContactRegion volumeAndCentroid(const Polyhedron& p, bool withSpread) {
  ContactRegion out;
  if (p.pointCount == 0) return out;
  Vec3 reference = Vec3::Zero();
  for (int k = 0; k < p.pointCount; ++k) reference += p[k];
  reference /= static_cast<double>(p.pointCount);
  double sixfold = 0;
  Vec3 moment = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // 120 int x x^T dV relative to the reference
  for (int f = 0; f < p.faceCount; ++f) {
    const int first = p.first(f), last = p.last(f);
    const Vec3 a = p[first] - reference;
    for (int k = first + 1; k + 1 < last; ++k) {
      const Vec3 b = p[k] - reference;
      const Vec3 c = p[k + 1] - reference;
      const double v6 = a.dot(b.cross(c));
      sixfold += v6;
      moment += v6 * (a + b + c);  // tetrahedron centroid (r + a + b + c) / 4, relative to r
      if (withSpread) {
        const Vec3 s = a + b + c;
        second +=
            v6 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
      }
    }
  }
  if (!(sixfold > 0) || !std::isfinite(sixfold)) return out;
  out.valid = true;
  out.volume = sixfold / 6.0;
  const Vec3 mean = moment / (4.0 * sixfold);
  out.centroid = reference + mean;
  if (withSpread) out.spread = second / (20.0 * sixfold) - mean * mean.transpose();
  return out;
}

}  // namespace

ContactRegion contactRegion(const Prism& a, const Pose& poseA, const Prism& b, const Pose& poseB,
                            double inflation, bool withSpread) {
  thread_local Scratch s;
  const double by = std::max(inflation, 0.0);
  // Work in a's body frame, where its inflated prism is axis-aligned.
  const Mat3 ra = poseA.orientation.toRotationMatrix();
  const Mat3 rb = poseB.orientation.toRotationMatrix();
  buildInflatedPrism(a, by, s);
  inflatedHalfSpaces(b, by, rb.transpose() * ra, rb.transpose() * (poseA.position - poseB.position),
                     s);
  for (const HalfSpace& hs : s.halfSpaces) {
    if (clipByHalfSpace(hs, s) == Clip::Empty) return ContactRegion{};
  }
  ContactRegion region = volumeAndCentroid(s.current, withSpread);
  if (region.valid) {
    region.centroid = poseA.toWorld(region.centroid);
    region.spread = ra * region.spread * ra.transpose();
  }
  return region;
}

}  // namespace claydem::geometry
