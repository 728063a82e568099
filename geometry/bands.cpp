#include "geometry/bands.hpp"

#include <algorithm>
#include <cmath>

namespace claydem::geometry {

namespace {

// A boundary chain of a convex polygon, monotone (non-decreasing) in x.
struct Chain {
  std::array<Vec2, SmallPolygon::kCapacity + 1> points;
  int size = 0;

  // Advances `cursor` to the segment that contains abscissa x (x inside the chain's range).
  void seek(int& cursor, double x) const {
    while (cursor + 2 < size && points[cursor + 1].x() <= x) ++cursor;
  }
  // The line of segment `cursor` evaluated at x.
  double lineAt(int cursor, double x) const {
    const Vec2& p = points[cursor];
    const Vec2& q = points[cursor + 1];
    const double dx = q.x() - p.x();
    if (dx <= 0) return p.y();
    return p.y() + (x - p.x()) * (q.y() - p.y()) / dx;
  }
};

}  // namespace

ChordPieces chordPieces(const SmallPolygon& polygon) {
  ChordPieces out;
  const int n = polygon.size;
  if (n < 3) return out;
  int left = 0, right = 0;
  for (int i = 1; i < n; ++i) {
    const Vec2& v = polygon[i];
    if (v.x() < polygon[left].x() || (v.x() == polygon[left].x() && v.y() < polygon[left].y()))
      left = i;
    if (v.x() > polygon[right].x() || (v.x() == polygon[right].x() && v.y() > polygon[right].y()))
      right = i;
  }
  out.xMin = polygon[left].x();
  out.xMax = polygon[right].x();
  if (!(out.xMax > out.xMin)) return out;

  // Counter-clockwise from the leftmost vertex runs along the lower chain to the rightmost;
  // from the rightmost on along the upper chain back to the leftmost.
  Chain lower, upper;
  for (int i = left;; i = i + 1 < n ? i + 1 : 0) {
    lower.points[lower.size++] = polygon[i];
    if (i == right) break;
  }
  for (int i = left;; i = i > 0 ? i - 1 : n - 1) {
    upper.points[upper.size++] = polygon[i];
    if (i == right) break;
  }

  // Breakpoints: every vertex abscissa, merged from both chains (both increasing in x).
  std::array<double, SmallPolygon::kCapacity + 2> xs;
  int nx = 0;
  int a = 0, b = 0;
  while (a < lower.size || b < upper.size) {
    double next;
    if (b >= upper.size || (a < lower.size && lower.points[a].x() <= upper.points[b].x())) {
      next = lower.points[a++].x();
    } else {
      next = upper.points[b++].x();
    }
    next = std::clamp(next, out.xMin, out.xMax);
    if (nx == 0 || next > xs[nx - 1]) xs[nx++] = next;
  }

  // Each piece takes the chain segments that contain its midpoint, so vertical edges at its
  // ends are excluded and the chord ends are exactly linear over the piece.
  int lc = 0, uc = 0;
  for (int k = 0; k + 1 < nx; ++k) {
    ChordPiece piece;
    piece.xa = xs[k];
    piece.xb = xs[k + 1];
    const double mid = 0.5 * (piece.xa + piece.xb);
    lower.seek(lc, mid);
    upper.seek(uc, mid);
    piece.loA = lower.lineAt(lc, piece.xa);
    piece.loB = lower.lineAt(lc, piece.xb);
    piece.hiA = upper.lineAt(uc, piece.xa);
    piece.hiB = upper.lineAt(uc, piece.xb);
    out.pieces[out.size++] = piece;
  }
  return out;
}

namespace detail {

AreaIntegrals integratePiecePart(const ChordPiece& piece, double x0, double x1) {
  // Chord ends linear in x: y_lo = lo0 + sl (x - x0), y_hi = hi0 + sh (x - x0) on [x0, x1].
  const double w = piece.width();
  const double sl = (piece.loB - piece.loA) / w;
  const double sh = (piece.hiB - piece.hiA) / w;
  const double lo0 = piece.loA + sl * (x0 - piece.xa);
  const double hi0 = piece.hiA + sh * (x0 - piece.xa);
  const double d = x1 - x0;
  // l(u) = l0 + s u with u = x - x0.
  const double l0 = hi0 - lo0;
  const double s = sh - sl;
  AreaIntegrals r;
  r.area = d * (l0 + 0.5 * s * d);
  // integral of x l dx = x0 * area + integral of u l du
  r.momentX = x0 * r.area + d * d * (0.5 * l0 + s * d / 3.0);
  // integral of (y_hi^2 - y_lo^2) / 2 du, each end quadratic in u
  const double q0 = 0.5 * (hi0 * hi0 - lo0 * lo0);
  const double q1 = hi0 * sh - lo0 * sl;
  const double q2 = 0.5 * (sh * sh - sl * sl);
  r.momentY = d * (q0 + d * (0.5 * q1 + d * q2 / 3.0));
  return r;
}

}  // namespace detail

AreaIntegrals integrateStrip(const ChordPieces& pieces, double x0, double x1) {
  AreaIntegrals sum;
  for (int q = 0; q < pieces.size; ++q) {
    const ChordPiece& piece = pieces.pieces[q];
    const double lo = std::max(piece.xa, x0);
    const double hi = std::min(piece.xb, x1);
    if (hi <= lo) continue;
    const AreaIntegrals part = detail::integratePiecePart(piece, lo, hi);
    sum.area += part.area;
    sum.momentX += part.momentX;
    sum.momentY += part.momentY;
  }
  return sum;
}

}  // namespace claydem::geometry
