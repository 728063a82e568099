// Template implementation of forEachBand (geometry/bands.hpp).
#pragma once

namespace claydem::geometry {

namespace detail {
// Integrals of one piece restricted to [x0, x1] (inside the piece), exact for linear chord ends.
AreaIntegrals integratePiecePart(const ChordPiece& piece, double x0, double x1);
}  // namespace detail

template <class Visitor>
void forEachBand(const ChordPieces& pieces, int count, Visitor&& visit) {
  if (pieces.size == 0 || count <= 0) return;
  const double x0 = pieces.xMin;
  const double w = (pieces.xMax - pieces.xMin) / count;
  int p = 0;
  for (int i = 0; i < count; ++i) {
    Band band;
    band.xa = x0 + i * w;
    band.xb = (i + 1 == count) ? pieces.xMax : x0 + (i + 1) * w;
    AreaIntegrals sum;
    while (p < pieces.size && pieces.pieces[p].xb <= band.xa) ++p;
    for (int q = p; q < pieces.size && pieces.pieces[q].xa < band.xb; ++q) {
      const ChordPiece& piece = pieces.pieces[q];
      const double lo = std::max(piece.xa, band.xa);
      const double hi = std::min(piece.xb, band.xb);
      if (hi <= lo) continue;
      const AreaIntegrals part = detail::integratePiecePart(piece, lo, hi);
      sum.area += part.area;
      sum.momentX += part.momentX;
      sum.momentY += part.momentY;
    }
    if (sum.area <= 0) continue;
    band.area = sum.area;
    band.cx = sum.momentX / sum.area;
    band.cy = sum.momentY / sum.area;
    visit(static_cast<const Band&>(band));
  }
}

}  // namespace claydem::geometry
