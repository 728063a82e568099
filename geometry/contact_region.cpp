#include "geometry/contact_region.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace claydem::geometry {
namespace {

// A convex polyhedron as shared vertices and faces, each face a list of vertex indices,
// counter-clockwise seen from outside. A vertex is stored once however many faces meet at it
// (a prism: 2n vertices for 6n face corners), so a clip classifies each vertex once.
// The arrays only grow (allocation free once warm); the counts say how much is in use.
struct Polyhedron {
  std::vector<Vec3> vertices;
  std::vector<int> corners;  // face f is corners[start[f] .. start[f + 1])
  std::vector<int> start;
  int vertexCount = 0, cornerCount = 0, faceCount = 0;

  // Room for `moreVertices`, `moreCorners` and `moreFaces` beyond what is in use.
  void reserve(int moreVertices, int moreCorners, int moreFaces) {
    grow(vertices, vertexCount + moreVertices);
    grow(corners, cornerCount + moreCorners);
    grow(start, faceCount + moreFaces + 1);
  }
  void clear() {
    vertexCount = cornerCount = faceCount = 0;
    grow(start, 1);
    start[0] = 0;
  }
  int addVertex(const Vec3& x) {
    vertices[static_cast<std::size_t>(vertexCount)] = x;
    return vertexCount++;
  }
  void addCorner(int vertex) { corners[static_cast<std::size_t>(cornerCount++)] = vertex; }
  void closeFace() { start[static_cast<std::size_t>(++faceCount)] = cornerCount; }
  // Drops the corners added since the last closed face.
  void dropOpenFace() { cornerCount = start[static_cast<std::size_t>(faceCount)]; }
  int openFaceSize() const { return cornerCount - start[static_cast<std::size_t>(faceCount)]; }
  const Vec3& vertex(int v) const { return vertices[static_cast<std::size_t>(v)]; }
  int corner(int k) const { return corners[static_cast<std::size_t>(k)]; }
  int first(int f) const { return start[static_cast<std::size_t>(f)]; }
  int last(int f) const { return start[static_cast<std::size_t>(f) + 1]; }

 private:
  template <class T>
  static void grow(std::vector<T>& v, int size) {
    if (v.size() < static_cast<std::size_t>(size)) v.resize(2 * static_cast<std::size_t>(size));
  }
};

struct HalfSpace {
  Vec3 normal;    // unit, outward
  double offset;  // the half-space is normal . x <= offset
};

// A clip's new vertex on the edge between two old vertices (ids in the old polyhedron).
struct Crossing {
  int inside, outside;  // old vertex ids
  int vertex;           // its id in the new polyhedron
};

struct Scratch {
  Polyhedron current, next;
  Vec3 lower, upper;  // a box around `current`
  std::vector<Vec2> polygon;
  std::vector<HalfSpace> halfSpaces;
  std::vector<double> side;  // per vertex of `current`: normal . x - offset
  // Per vertex of `current`: its id in `next`, -1 if cut off.
  std::vector<int> renumber;
  std::vector<Crossing> crossings;
  std::vector<int> capNext;  // per vertex of `next`: the following cap vertex, -1 if none
  std::vector<std::pair<double, int>> order;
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

// The inflated prism in its own body frame: vertices 0..n-1 on the bottom facet, n..2n-1 on
// the top; faces bottom facet, top facet, then the lateral faces.
void buildInflatedPrism(const Prism& prism, double by, Scratch& s) {
  inflatePolygon(prism.polygon(), by, s.polygon);
  const double h = 0.5 * prism.thickness() + by;
  const int n = static_cast<int>(s.polygon.size());
  Polyhedron& p = s.current;
  p.clear();
  p.reserve(2 * n, 6 * n, n + 2);
  for (double z : {-h, h}) {
    for (const Vec2& q : s.polygon) p.addVertex(Vec3(q.x(), q.y(), z));
  }
  for (int i = n - 1; i >= 0; --i) p.addCorner(i);  // seen from below
  p.closeFace();
  for (int i = 0; i < n; ++i) p.addCorner(n + i);
  p.closeFace();
  for (int i = 0; i < n; ++i) {
    const int j = i + 1 < n ? i + 1 : 0;
    p.addCorner(i);
    p.addCorner(j);
    p.addCorner(n + j);
    p.addCorner(n + i);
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

// The new vertex on the edge from an inside to an outside vertex, made once for the two
// faces that share the edge (they run along it in opposite directions), computed from the
// inside end.
int crossingVertex(int inside, int outside, const Polyhedron& in, Scratch& s) {
  for (const Crossing& c : s.crossings) {
    if (c.inside == inside && c.outside == outside) return c.vertex;
  }
  const double sa = s.side[static_cast<std::size_t>(inside)];
  const double sb = s.side[static_cast<std::size_t>(outside)];
  const Vec3& a = in.vertex(inside);
  const Vec3& b = in.vertex(outside);
  const int v = s.next.addVertex(a + (b - a) * (sa / (sa - sb)));
  s.capNext[static_cast<std::size_t>(v)] = -1;
  s.crossings.push_back({inside, outside, v});
  return v;
}

// The cap's vertices ordered by angle about their mean, counter-clockwise seen from outside
// (along the half-space's normal): the fallback when the crossings do not chain into one
// loop (faces nearly in the plane, whose vertices' sides alternate in sign by round-off).
void capByAngle(const HalfSpace& hs, Scratch& s) {
  Polyhedron& out = s.next;
  Vec3 mean = Vec3::Zero();
  for (const Crossing& c : s.crossings) mean += out.vertex(c.vertex);
  mean /= static_cast<double>(s.crossings.size());
  const Vec3 u = hs.normal.unitOrthogonal();
  const Vec3 w = hs.normal.cross(u);
  s.order.clear();
  for (const Crossing& c : s.crossings) {
    const Vec3 r = out.vertex(c.vertex) - mean;
    const double x = r.dot(u), y = r.dot(w);
    s.order.emplace_back(x == 0 && y == 0 ? 0.0 : pseudoAngle(y, x), c.vertex);
  }
  std::sort(s.order.begin(), s.order.end());
  for (const auto& [angle, v] : s.order) out.addCorner(v);
}

// Sutherland-Hodgman on every face (an inside vertex is kept, an edge crossing the plane gets
// a new vertex), then the cap on the plane. A clipped face leaves the half-space at one
// crossing and re-enters at the next, and the cap runs along that cut the other way: from
// the re-entry crossing to the leaving one, which chains the cap's vertices in order.
Clip clipByHalfSpace(const HalfSpace& hs, Scratch& s) {
  // The whole box inside the half-space: nothing to cut (most of the other prism's lateral
  // faces once the region is a thin sliver).
  const Vec3 centre = 0.5 * (s.lower + s.upper), half = 0.5 * (s.upper - s.lower);
  if (hs.normal.dot(centre) + hs.normal.cwiseAbs().dot(half) <= hs.offset) return Clip::Unchanged;
  const Polyhedron& in = s.current;
  const std::size_t vertices = static_cast<std::size_t>(in.vertexCount);
  if (s.side.size() < vertices) s.side.resize(2 * vertices);
  if (s.renumber.size() < vertices) s.renumber.resize(2 * vertices);
  double lowest = INFINITY, highest = -INFINITY;
  for (int v = 0; v < in.vertexCount; ++v) {
    const double d = hs.normal.dot(in.vertex(v)) - hs.offset;
    s.side[static_cast<std::size_t>(v)] = d;
    lowest = std::min(lowest, d);
    highest = std::max(highest, d);
  }
  if (highest <= 0) return Clip::Unchanged;
  if (lowest > 0) return Clip::Empty;

  // A convex face clipped by a plane gains at most one corner; the cap has at most one
  // vertex per face.
  Polyhedron& out = s.next;
  out.clear();
  out.reserve(in.vertexCount + in.faceCount, in.cornerCount + 2 * in.faceCount, in.faceCount + 1);
  if (s.capNext.size() < out.vertices.size()) s.capNext.resize(out.vertices.size());
  s.crossings.clear();
  s.lower = Vec3::Constant(INFINITY);
  s.upper = Vec3::Constant(-INFINITY);
  for (int v = 0; v < in.vertexCount; ++v) {
    int& id = s.renumber[static_cast<std::size_t>(v)];
    id = -1;
    if (s.side[static_cast<std::size_t>(v)] <= 0) {
      id = out.addVertex(in.vertex(v));
      s.lower = s.lower.cwiseMin(in.vertex(v));
      s.upper = s.upper.cwiseMax(in.vertex(v));
    }
  }
  bool chained = true;
  for (int f = 0; f < in.faceCount; ++f) {
    const int first = in.first(f), last = in.last(f);
    int leaving = -1, entering = -1;
    for (int k = first; k < last; ++k) {
      const int a = in.corner(k);
      const int b = in.corner(k + 1 < last ? k + 1 : first);
      const bool aInside = s.side[static_cast<std::size_t>(a)] <= 0;
      const bool bInside = s.side[static_cast<std::size_t>(b)] <= 0;
      if (aInside) out.addCorner(s.renumber[static_cast<std::size_t>(a)]);
      if (aInside != bInside) {
        const int x = aInside ? crossingVertex(a, b, in, s) : crossingVertex(b, a, in, s);
        out.addCorner(x);
        if (aInside) {
          chained = chained && leaving < 0;
          leaving = x;
        } else {
          chained = chained && entering < 0;
          entering = x;
        }
      }
    }
    if (leaving >= 0 && entering >= 0) {
      int& next = s.capNext[static_cast<std::size_t>(entering)];
      chained = chained && next < 0;
      next = leaving;
    } else if (leaving >= 0 || entering >= 0) {
      chained = false;
    }
    if (out.openFaceSize() >= 3) {
      out.closeFace();
    } else {
      out.dropOpenFace();
    }
  }
  for (const Crossing& c : s.crossings) {
    s.lower = s.lower.cwiseMin(out.vertex(c.vertex));
    s.upper = s.upper.cwiseMax(out.vertex(c.vertex));
  }
  const int caps = static_cast<int>(s.crossings.size());
  if (caps >= 3) {
    // Follow the chain from the first crossing; it must close after visiting every one.
    int steps = 0;
    if (chained) {
      const int start = s.crossings.front().vertex;
      int v = start;
      do {
        out.addCorner(v);
        v = s.capNext[static_cast<std::size_t>(v)];
        ++steps;
      } while (v >= 0 && v != start && steps <= caps);
      chained = v == start && steps == caps;
    }
    if (!chained) {
      out.dropOpenFace();
      capByAngle(hs, s);
    }
    out.closeFace();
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
  if (p.vertexCount == 0) return out;
  Vec3 reference = Vec3::Zero();
  for (int v = 0; v < p.vertexCount; ++v) reference += p.vertex(v);
  reference /= static_cast<double>(p.vertexCount);
  double sixfold = 0;
  Vec3 moment = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // 120 int x x^T dV relative to the reference
  for (int f = 0; f < p.faceCount; ++f) {
    const int first = p.first(f), last = p.last(f);
    const Vec3 a = p.vertex(p.corner(first)) - reference;
    for (int k = first + 1; k + 1 < last; ++k) {
      const Vec3 b = p.vertex(p.corner(k)) - reference;
      const Vec3 c = p.vertex(p.corner(k + 1)) - reference;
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
