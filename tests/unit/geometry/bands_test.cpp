// Chord pieces and the paper's bands (SPEC 3): exact areas and centroids for any N.
#include "geometry/bands.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/quadrature.hpp"
#include "support/reference_integrals.hpp"

namespace claydem::geometry {
namespace {

SmallPolygon heptagon() {
  SmallPolygon p;
  const double pts[7][2] = {{280, 0},    {170, 210},   {-50, 290}, {-250, 140},
                            {-270, -90}, {-100, -260}, {150, -240}};
  for (auto& v : pts) p.push({v[0], v[1]});
  return p;
}

TEST(Bands, PiecesReproduceAreaAndCentroid) {
  const SmallPolygon p = heptagon();
  const ChordPieces pieces = chordPieces(p);
  EXPECT_EQ(pieces.size, 6);  // seven distinct abscissae
  const AreaIntegrals all = integrateStrip(pieces, -1e9, 1e9);
  EXPECT_NEAR(all.area, area(p), 1e-9 * area(p));
  EXPECT_NEAR(all.momentX / all.area, centroid(p).x(), 1e-9);
  EXPECT_NEAR(all.momentY / all.area, centroid(p).y(), 1e-9);
  for (int i = 0; i < pieces.size; ++i) {
    const ChordPiece& c = pieces.pieces[i];
    EXPECT_LT(c.xa, c.xb);
    for (double x : {c.xa + 1e-9 * c.width(), 0.5 * (c.xa + c.xb), c.xb - 1e-9 * c.width()}) {
      const testing::Chord ref = testing::polygonChord(p, x);
      const double t = (x - c.xa) / c.width();
      EXPECT_NEAR(c.loA + t * (c.loB - c.loA), ref.lo, 1e-6);
      EXPECT_NEAR(c.hiA + t * (c.hiB - c.hiA), ref.hi, 1e-6);
    }
  }
}

TEST(Bands, VerticalEdgesAndRectangles) {
  SmallPolygon p;
  p.push({0, 0});
  p.push({10, 0});
  p.push({10, 4});
  p.push({0, 4});
  const ChordPieces pieces = chordPieces(p);
  ASSERT_EQ(pieces.size, 1);
  EXPECT_DOUBLE_EQ(pieces.pieces[0].hiA - pieces.pieces[0].loA, 4.0);
  int seen = 0;
  forEachBand(pieces, 5, [&](const Band& b) {
    EXPECT_NEAR(b.area, 8.0, 1e-12);
    EXPECT_NEAR(b.meanChord(), 4.0, 1e-12);
    EXPECT_NEAR(b.cx, b.xa + 1.0, 1e-12);
    EXPECT_NEAR(b.cy, 2.0, 1e-12);
    ++seen;
  });
  EXPECT_EQ(seen, 5);
}

TEST(Bands, BandAreasAndCentroidsAreExactForAnyCount) {
  const SmallPolygon p = heptagon();
  const ChordPieces pieces = chordPieces(p);
  for (int n : {1, 3, 8, 64, 4096}) {
    double total = 0, mx = 0, my = 0;
    int visited = 0;
    const double w = (pieces.xMax - pieces.xMin) / n;
    forEachBand(pieces, n, [&](const Band& b) {
      EXPECT_NEAR(b.width(), w, 1e-9 * w);
      total += b.area;
      mx += b.area * b.cx;
      my += b.area * b.cy;
      if (n <= 64) {
        auto chord = [&](double x) { return testing::polygonChord(p, x).length(); };
        const double ref = testing::integrateRelative(chord, b.xa, b.xb, 1e-13, 4);
        EXPECT_NEAR(b.area, ref, 1e-9 * ref + 1e-9);
        const double refX = testing::integrateRelative([&](double x) { return x * chord(x); }, b.xa,
                                                       b.xb, 1e-13, 4);
        EXPECT_NEAR(b.cx, refX / ref, 1e-7);
        EXPECT_GE(b.cx, b.xa - 1e-9);
        EXPECT_LE(b.cx, b.xb + 1e-9);
      }
      ++visited;
    });
    EXPECT_EQ(visited, n);
    EXPECT_NEAR(total, area(p), 1e-9 * area(p)) << n;
    EXPECT_NEAR(mx / total, centroid(p).x(), 1e-8) << n;
    EXPECT_NEAR(my / total, centroid(p).y(), 1e-8) << n;
  }
}

}  // namespace
}  // namespace claydem::geometry
