// Brute-force references for the colloidal kernels: the defining integrals of SPEC 4-5
// evaluated by adaptive quadrature over the overlap I, with chords found by intersecting
// vertical lines with the two projected facets (independent of geometry/bands and of the
// kernels' closed forms).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/pair_frame.hpp"
#include "physics/laws/double_layer.hpp"
#include "physics/wrench.hpp"
#include "support/quadrature.hpp"

namespace claydem::testing {

struct Chord {
  double lo = 0, hi = 0;
  double length() const { return std::max(0.0, hi - lo); }
};

// [y_lo, y_hi] of a convex polygon on the vertical line at x (empty if the line misses it).
inline Chord polygonChord(const geometry::SmallPolygon& p, double x) {
  Chord c{1e300, -1e300};
  for (int i = 0; i < p.size; ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size];
    const double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
    if (x < lo || x > hi) continue;
    double y;
    if (hi - lo <= 0) {
      c.lo = std::min({c.lo, a.y(), b.y()});
      c.hi = std::max({c.hi, a.y(), b.y()});
      continue;
    }
    y = a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x());
    c.lo = std::min(c.lo, y);
    c.hi = std::max(c.hi, y);
  }
  return c;
}

inline Chord overlapChord(const geometry::PairFrame& f, double x) {
  const Chord a = polygonChord(f.facet1, x);
  const Chord b = polygonChord(f.facet2, x);
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

inline void overlapExtent(const geometry::PairFrame& f, double& x0, double& x1) {
  double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
  for (int i = 0; i < f.facet1.size; ++i) {
    a0 = std::min(a0, f.facet1[i].x());
    a1 = std::max(a1, f.facet1[i].x());
  }
  for (int i = 0; i < f.facet2.size; ++i) {
    b0 = std::min(b0, f.facet2[i].x());
    b1 = std::max(b1, f.facet2[i].x());
  }
  x0 = std::max(a0, b0);
  x1 = std::min(a1, b1);
}

// Double layer: int_I p(h(x) + shift) dA along z with its first moment, at mid-plane points.
inline physics::Wrench referenceDoubleLayer(const geometry::PairFrame& f,
                                            const physics::DoubleLayerLadder& ladder, double shift,
                                            double tolerance = 1e-10) {
  double x0, x1;
  overlapExtent(f, x0, x1);
  auto p = [&](double x) { return ladder.pressure(f.gapAt(x) + shift); };
  const double force = integrateRelative(
      [&](double x) { return overlapChord(f, x).length() * p(x); }, x0, x1, tolerance, 256);
  const double mx = integrateRelative(
      [&](double x) { return x * overlapChord(f, x).length() * p(x); }, x0, x1, tolerance, 256);
  const double my = integrateRelative(
      [&](double x) {
        const Chord c = overlapChord(f, x);
        return c.length() > 0 ? 0.5 * (c.hi * c.hi - c.lo * c.lo) * p(x) : 0.0;
      },
      x0, x1, tolerance, 256);
  physics::Wrench w;
  w.reference = f.origin;
  w.force = force * f.z;
  w.moment = my * f.x - mx * f.y;
  return w;
}

// Van der Waals: int over platelet 1' of f(D + shift) along -n2, D a point's distance from
// platelet 2's facing plane, with the exact first moment; the inner integral runs along the
// z-line between platelet 1's two facet planes.
inline physics::Wrench referenceVanDerWaals(const geometry::PairFrame& f, double hamaker, double t1,
                                            double t2, double shift, double tolerance = 1e-9) {
  double x0, x1;
  overlapExtent(f, x0, x1);
  const double scale = hamaker / (2 * std::numbers::pi);
  auto density = [&](double d) { return scale * (std::pow(d, -4) - std::pow(d + t2, -4)); };
  const double length = t1 / f.n1.dot(f.z);  // z-extent of platelet 1 on a z-line
  // Along the z-line through (x, 0): s from s1 = h/2 (the facing facet) to s1 + length.
  auto line = [&](double x, int moment) {
    const double s1 = 0.5 * f.gapAt(x);
    auto g = [&](double s) {
      const Vec3 r = f.toWorld(x, 0.0, s);
      const double d = f.distanceFromPlane2(r) + shift;
      return (moment == 1 ? s : 1.0) * density(d);
    };
    return integrateRelative(g, s1, s1 + length, 1e-11, 8);
  };
  double force = 0, mx = 0, my = 0, mz = 0;
  force = integrateRelative([&](double x) { return overlapChord(f, x).length() * line(x, 0); }, x0,
                            x1, tolerance, 256);
  mx = integrateRelative([&](double x) { return x * overlapChord(f, x).length() * line(x, 0); }, x0,
                         x1, tolerance, 256);
  my = integrateRelative(
      [&](double x) {
        const Chord c = overlapChord(f, x);
        return c.length() > 0 ? 0.5 * (c.hi * c.hi - c.lo * c.lo) * line(x, 0) : 0.0;
      },
      x0, x1, tolerance, 256);
  mz = integrateRelative([&](double x) { return overlapChord(f, x).length() * line(x, 1); }, x0, x1,
                         tolerance, 256);
  physics::Wrench w;
  w.reference = f.origin;
  w.force = -force * f.n2;
  w.moment = -(mx * f.x + my * f.y + mz * f.z).cross(f.n2);
  return w;
}

}  // namespace claydem::testing
