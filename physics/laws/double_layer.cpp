#include "physics/laws/double_layer.hpp"

#include <algorithm>

#include "physics/ladder_integral.hpp"
#include "physics/laws/separation_floor.hpp"

namespace claydem::physics {

double DoubleLayerLadder::value(int level, double h) const {
  const double zeta = std::max(0.0, halfKappa_ * h);
  // Level 0, the pressure itself (every quadrature node), interpolates c alone: the same
  // arithmetic as tails(zeta)[0], without the three tail levels.
  if (level == 0) return pressureScale_ * table_->excessPressure(zeta);
  double scale = pressureScale_;
  for (int k = 0; k < level; ++k) scale *= lengthScale_;
  return scale * table_->tails(zeta)[level];
}

std::array<double, DoubleLayerLadder::kMaxLevel + 1> DoubleLayerLadder::levels(double h) const {
  std::array<double, kMaxLevel + 1> out = table_->tails(std::max(0.0, halfKappa_ * h));
  double scale = pressureScale_;
  for (int k = 0; k <= kMaxLevel; ++k) {
    out[k] *= scale;
    scale *= lengthScale_;
  }
  return out;
}

double DoubleLayerLadder::smoothLength(double h) const {
  return lengthScale_ * table_->smoothScale(std::max(0.0, halfKappa_ * h));
}

double DoubleLayerLadder::pressure(double h) const {
  return pressureScale_ * table_->excessPressure(std::max(0.0, halfKappa_ * h));
}

namespace {

// A force density along z acting on mid-plane points: from the integrals
// F = int p dA, Mx = int x p dA, My = int y p dA (local coordinates about the origin)
// the force is F z and the moment about the origin (x X + y Y) x z F = My X - Mx Y.
Wrench midPlaneWrench(const geometry::PairFrame& frame, double force, double momentX,
                      double momentY) {
  Wrench w;
  w.reference = frame.origin;
  w.force = force * frame.z;
  w.moment = momentY * frame.x - momentX * frame.y;
  return w;
}

}  // namespace

Wrench doubleLayerExact(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        const DoubleLayerLadder& ladder, double shift) {
  double force = 0, momentX = 0, momentY = 0;
  if (pieces.size == 0) return midPlaneWrench(frame, 0, 0, 0);
  // The pressure falls like exp(-kappa h) (c ~ exp(-2 zeta)): a piece whose separations all
  // exceed the overlap's smallest by 40 / kappa (zeta by 20) contributes below 1e-17 of the
  // force and is skipped. h is linear in x, so its minimum over I is at one end.
  const double hMin = std::max(std::min(frame.gapAt(pieces.xMin), frame.gapAt(pieces.xMax)) + shift,
                               kMinSeparation);
  const double hNegligible = hMin + 40.0 * ladder.debyeLength();
  // Separations at the piece boundaries with their ladders, shared by adjacent pieces.
  double hStart = std::max(frame.gapAt(pieces.pieces[0].xa) + shift, kMinSeparation);
  LadderLevels<DoubleLayerLadder> atStart{};
  bool startReady = false;
  double hConstant = -1, pConstant = 0;  // the pressure at the last constant separation
  for (int q = 0; q < pieces.size; ++q) {
    const geometry::ChordPiece& piece = pieces.pieces[q];
    const double d = piece.width();
    const double rawEnd = frame.gapAt(piece.xb) + shift;
    const double hEnd = std::max(rawEnd, kMinSeparation);
    if (std::min(hStart, hEnd) > hNegligible) {
      hStart = hEnd;
      startReady = false;
      continue;
    }
    const double slope = (hEnd == rawEnd && hStart == frame.gapAt(piece.xa) + shift)
                             ? frame.hSlope
                             : (hEnd - hStart) / d;
    // Along the piece, u = x - xa in [0, d]: h = h(xa) + shift + hSlope u.
    std::array<double, 3> m;
    if (slope == 0) {
      // Parallel facets: the pressure is constant, int_0^d u^j p du = p d^(j+1) / (j + 1),
      // one table lookup for all pieces at the same separation.
      if (hStart != hConstant) {
        hConstant = hStart;
        pConstant = ladder.pressure(hStart);
      }
      m = {pConstant * d, pConstant * d * d / 2.0, pConstant * d * d * d / 3.0};
      startReady = false;
    } else if (useQuadrature(ladder, hStart, slope, d)) {
      // Gauss-Legendre of the pressure alone: the ladder levels at the ends are not needed.
      m = quadratureMoments<2>(ladder, 0, hStart, slope, d);
      startReady = false;
    } else {
      if (!startReady) atStart = ladder.levels(hStart);
      const LadderLevels<DoubleLayerLadder> atEnd = ladder.levels(hEnd);
      m = segmentMoments<2>(ladder, 0, hStart, slope, d, atStart, atEnd);
      atStart = atEnd;
      startReady = true;
    }
    const geometry::ChordWeights w = geometry::chordWeights(piece);
    force += w.area(m);
    momentX += w.momentX(m);
    momentY += w.momentY(m);
    hStart = hEnd;
  }
  return midPlaneWrench(frame, force, momentX, momentY);
}

Wrench doubleLayerBands(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        int bands, const DoubleLayerLadder& ladder, double shift) {
  double force = 0, momentX = 0, momentY = 0;
  geometry::forEachBand(pieces, bands, [&](const geometry::Band& band) {
    // Eq. 1: F_i = 2 n k T a_i [cosh phi_m(kappa h_i / 2) - 1], h_i at the band centroid.
    const double f =
        band.area * ladder.pressure(std::max(frame.gapAt(band.cx) + shift, kMinSeparation));
    force += f;
    momentX += f * band.cx;
    momentY += f * band.cy;
  });
  return midPlaneWrench(frame, force, momentX, momentY);
}

double doubleLayerEnergy(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                         const DoubleLayerLadder& ladder, double shift) {
  double energy = 0;
  for (int q = 0; q < pieces.size; ++q) {
    const geometry::ChordPiece& piece = pieces.pieces[q];
    const double d = piece.width();
    // The same floored separations as doubleLayerExact, so that the two describe one field.
    const SeparationSegment s = floorSegment(frame.gapAt(piece.xa) + shift, frame.hSlope, d);
    // int_0^d u^j T_1(h0 + slope u) du, j = 0, 1: the closed form needs T_3, the ladder's top.
    const std::array<double, 2> m = segmentMoments<1>(ladder, 1, s.start, s.slope, d);
    const geometry::ChordWeights w = geometry::chordWeights(piece);
    energy += w.area({m[0], m[1], 0.0});
  }
  return energy;
}

}  // namespace claydem::physics
