// Chords and bands of the overlap polygon I (SPEC 3, paper Figure 1b).
//
// Between consecutive vertex abscissae a convex polygon's chord [y_lo(x), y_hi(x)] has
// linear ends: I is a sequence of "pieces" on which the chord length l(x) is linear and the
// y-moment density (y_hi^2 - y_lo^2) / 2 is quadratic. The paper's bands divide I's
// x-extent into N equal widths w; each band keeps its exact area a_i and area centroid
// (x_i, y_i), with l_i = a_i / w, so band sums reproduce I's area for any N.
#pragma once

#include <array>

#include "geometry/polygon_clip.hpp"

namespace claydem::geometry {

// No default member initialisers: ChordPieces holds kCapacity (128) of them in a fixed
// array, which would otherwise be zeroed (6 KiB, ~770 instructions) on every pair
// evaluation although only the first `size` are ever read. Value-initialise (ChordPiece{})
// where zeros are wanted.
struct ChordPiece {
  double xa, xb;    // abscissa range, xa < xb [nm]
  double loA, loB;  // y_lo at xa and xb
  double hiA, hiB;  // y_hi at xa and xb

  double width() const { return xb - xa; }
};

// Polynomial weights of a piece in u = x - xa, for integrals over I of a density that
// depends on x only: chord l(u) = l0 + ls u; area moment in x, x l = x0 + x1 u + x2 u^2;
// area moment in y, (y_hi^2 - y_lo^2) / 2 = y0 + y1 u + y2 u^2.
struct ChordWeights {
  double l0 = 0, ls = 0;
  double x0 = 0, x1 = 0, x2 = 0;
  double y0 = 0, y1 = 0, y2 = 0;

  // Given m[j] = integral of u^j p(u) du over the piece: the integrals of p dA, x p dA, y p dA.
  double area(const std::array<double, 3>& m) const { return l0 * m[0] + ls * m[1]; }
  double momentX(const std::array<double, 3>& m) const { return x0 * m[0] + x1 * m[1] + x2 * m[2]; }
  double momentY(const std::array<double, 3>& m) const { return y0 * m[0] + y1 * m[1] + y2 * m[2]; }
};

inline ChordWeights chordWeights(const ChordPiece& piece) {
  const double d = piece.width();
  const double sl = (piece.loB - piece.loA) / d;
  const double sh = (piece.hiB - piece.hiA) / d;
  ChordWeights w;
  w.l0 = piece.hiA - piece.loA;
  w.ls = sh - sl;
  w.x0 = piece.xa * w.l0;
  w.x1 = w.l0 + piece.xa * w.ls;
  w.x2 = w.ls;
  w.y0 = 0.5 * (piece.hiA * piece.hiA - piece.loA * piece.loA);
  w.y1 = piece.hiA * sh - piece.loA * sl;
  w.y2 = 0.5 * (sh * sh - sl * sl);
  return w;
}

struct ChordPieces {
  std::array<ChordPiece, SmallPolygon::kCapacity> pieces;
  int size = 0;
  double xMin = 0, xMax = 0;
};

// Splits a counter-clockwise convex polygon into chord pieces, left to right.
ChordPieces chordPieces(const SmallPolygon& polygon);

// Exact integrals over the part of the pieces with x in [x0, x1]:
// area, first moments integral x dA and integral y dA.
struct AreaIntegrals {
  double area = 0;
  double momentX = 0;
  double momentY = 0;
};
AreaIntegrals integrateStrip(const ChordPieces& pieces, double x0, double x1);

struct Band {
  double xa = 0, xb = 0;  // band edges [nm]
  double area = 0;        // a_i [nm^2]
  double cx = 0, cy = 0;  // area centroid (x_i, y_i) [nm]; meaningful when area > 0
  double width() const { return xb - xa; }
  double meanChord() const { return area / (xb - xa); }  // l_i = a_i / w
};

// Calls visit(const Band&) for each of the N equal bands of I's x-extent, left to right,
// skipping bands of zero area. Cost O(N + pieces).
template <class Visitor>
void forEachBand(const ChordPieces& pieces, int count, Visitor&& visit);

}  // namespace claydem::geometry

#include "geometry/bands_impl.hpp"
