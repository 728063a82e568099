#include "physics/laws/van_der_waals_midplane.hpp"

#include <algorithm>
#include <utility>

#include "physics/ladder_integral.hpp"
#include "physics/laws/separation_floor.hpp"

namespace claydem::physics {

namespace {

// Distance-from-plane-2 profile of platelet 1's facing facet along a mid-plane segment:
// D(u) = start + slope u for u = x - xa in [0, width]; end = D(width), evaluated from the
// segment's own end abscissa (equal to start + slope width up to rounding), so that
// adjacent pieces share it bitwise and the ladder levels there are evaluated once.
struct DistanceProfile {
  double start = 0;
  double slope = 0;
  double end = 0;
};

DistanceProfile facetDistance(const geometry::PairFrame& frame, double xa, double width,
                              double shift) {
  const double c = frame.cosHalf;
  const SeparationSegment s = floorSegment(c * frame.gapAt(xa) + shift, c * frame.hSlope, width);
  return {s.start, s.slope, s.start + s.slope * width};
}

DistanceProfile pieceDistance(const geometry::PairFrame& frame, const geometry::ChordPiece& piece,
                              double shift) {
  DistanceProfile D = facetDistance(frame, piece.xa, piece.width(), shift);
  D.end = std::max(frame.cosHalf * frame.gapAt(piece.xb) + shift, kMinSeparation);
  return D;
}

// The exact kernel, compiled twice: Parallel (h'(x) = 0 exactly, so every distance profile
// is constant) reads T_1 and T_2 once per distance instead of integrating them; the general
// loop is left without that branch.
template <bool Parallel>
Wrench exactKernel(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                   const VanDerWaalsSlabLadder& ladder, double thickness1, double shift) {
  const double c = frame.cosHalf;
  const double t1 = thickness1;
  double force = 0;               // integral of l Phi dx
  double mx = 0, my = 0, mz = 0;  // integral of (r - origin) f dV in local axes
  // Ladder levels at piece ends, shared by adjacent pieces and evaluated only where a
  // closed form needs them (the quadrature branch evaluates the kernel itself).
  struct CachedLevels {
    const VanDerWaalsSlabLadder* ladder;
    double h = -1;
    bool ready = false;
    LadderLevels<VanDerWaalsSlabLadder> values{};
    const LadderLevels<VanDerWaalsSlabLadder>& at(double where) {
      if (!ready || where != h) {
        values = ladder->levels(where);
        h = where;
        ready = true;
      }
      return values;
    }
  };
  CachedLevels nearStart{&ladder}, farStart{&ladder}, nearEnd{&ladder}, farEnd{&ladder};
  // {T_1, T_2} at the last constant distance (parallel facets), near and far facet.
  struct Constant {
    double h = -1;
    std::array<double, 2> t{};
  };
  Constant nearConstant, farConstant;
  for (int q = 0; q < pieces.size; ++q) {
    const geometry::ChordPiece& piece = pieces.pieces[q];
    const double d = piece.width();
    const DistanceProfile D = pieceDistance(frame, piece, shift);
    // int_0^d u^j T_1(h0 + slope u) du (j <= 2) and u^j T_2 (j <= 1), in one pass over the
    // quadrature nodes where quadrature applies.
    struct Moments {
      std::array<double, 3> t1{};
      std::array<double, 2> t2{};
    };
    auto moments = [&](double h0, double h1, CachedLevels& start, CachedLevels& end,
                       Constant& constant) {
      Moments m;
      if constexpr (Parallel) {
        // Parallel facets: T_1 and T_2 are constant along the piece,
        // int_0^d u^j T du = T d^(j+1) / (j + 1), evaluated once for every piece at h0.
        if (h0 != constant.h) {
          constant.h = h0;
          constant.t = ladder.levels12(h0);
        }
        const double level1 = constant.t[0], level2 = constant.t[1];
        m.t1 = {level1 * d, level1 * d * d / 2.0, level1 * d * d * d / 3.0};
        m.t2 = {level2 * d, level2 * d * d / 2.0};
        return m;
      }
      if (useQuadrature(ladder, h0, D.slope, d)) {
        visitQuadratureNodes(ladder, h0, D.slope, d, [&](double u, double weight) {
          const auto t = ladder.levels12(h0 + D.slope * u);
          const double a1 = weight * t[0], a2 = weight * t[1];
          m.t1[0] += a1;
          m.t1[1] += a1 * u;
          m.t1[2] += a1 * u * u;
          m.t2[0] += a2;
          m.t2[1] += a2 * u;
        });
        return m;
      }
      const auto& s0 = start.at(h0);
      const auto& s1 = end.at(h1);
      m.t1 = segmentMoments<2>(ladder, 1, h0, D.slope, d, s0, s1);
      m.t2 = segmentMoments<1>(ladder, 2, h0, D.slope, d, s0, s1);
      return m;
    };
    const Moments nearM = moments(D.start, D.end, nearStart, nearEnd, nearConstant);  // T_k(D)
    const Moments farM =
        moments(D.start + t1, D.end + t1, farStart, farEnd, farConstant);  // T_k(D + t1)
    const auto& near1 = nearM.t1;
    const auto& far1 = farM.t1;
    const auto& near2 = nearM.t2;
    const auto& far2 = farM.t2;
    std::swap(nearStart, nearEnd);
    std::swap(farStart, farEnd);
    std::array<double, 3> phi;
    for (int j = 0; j < 3; ++j) phi[j] = (near1[j] - far1[j]) / c;

    const geometry::ChordWeights w = geometry::chordWeights(piece);
    force += w.area(phi);
    mx += w.momentX(phi);
    my += w.momentY(phi);
    // Height along z: on the z-line, s = s1 + (D' - D) / c for distance D' in [D, D + t1],
    // with s1(u) = h(x)/2 the facing facet's height; so
    // int s f ds = s1 Phi + [T_2(D) - T_2(D + t1) - t1 T_1(D + t1)] / c^2.
    const double s1a = 0.5 * frame.gapAt(piece.xa);
    const double s1s = 0.5 * frame.hSlope;
    mz += w.l0 * s1a * phi[0] + (w.l0 * s1s + w.ls * s1a) * phi[1] + w.ls * s1s * phi[2];
    mz +=
        (w.l0 * (near2[0] - far2[0] - t1 * far1[0]) + w.ls * (near2[1] - far2[1] - t1 * far1[1])) /
        (c * c);
  }
  Wrench w;
  w.reference = frame.origin;
  w.force = -force * frame.n2;
  const Vec3 firstMoment = mx * frame.x + my * frame.y + mz * frame.z;
  w.moment = -firstMoment.cross(frame.n2);
  return w;
}

}  // namespace

Wrench vanDerWaalsExact(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        const VanDerWaalsSlabLadder& ladder, double thickness1, double shift) {
  // With h'(x) = 0 the floored profiles (separation_floor.hpp) are constant as well.
  return frame.hSlope == 0 ? exactKernel<true>(frame, pieces, ladder, thickness1, shift)
                           : exactKernel<false>(frame, pieces, ladder, thickness1, shift);
}

Wrench vanDerWaalsBands(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        int bands, const VanDerWaalsSlabLadder& ladder, double thickness1,
                        double shift) {
  const double c = frame.cosHalf;
  const double t1 = thickness1;
  Wrench w;
  w.reference = frame.origin;
  Vec3 moment = Vec3::Zero();
  double total = 0;
  geometry::forEachBand(pieces, bands, [&](const geometry::Band& band) {
    const double width = band.width();
    const DistanceProfile D = facetDistance(frame, band.xa, width, shift);
    const double near1 = segmentMoments<0>(ladder, 1, D.start, D.slope, width)[0];
    const double far1 = segmentMoments<0>(ladder, 1, D.start + t1, D.slope, width)[0];
    const double f = band.meanChord() * (near1 - far1) / c;
    // Band centre: above (x_i, y_i), halfway between platelet 1's facet planes (Eq. 11).
    const double height = 0.5 * frame.gapAt(band.cx) + 0.5 * t1 / c;
    const Vec3 arm = band.cx * frame.x + band.cy * frame.y + height * frame.z;
    total += f;
    moment += f * arm;
  });
  w.force = -total * frame.n2;
  w.moment = -moment.cross(frame.n2);
  return w;
}

double vanDerWaalsMidPlaneEnergy(const geometry::PairFrame& frame,
                                 const geometry::ChordPieces& pieces,
                                 const VanDerWaalsSlabLadder& ladder, double thickness1,
                                 double shift) {
  double energy = 0;
  for (int q = 0; q < pieces.size; ++q) {
    const geometry::ChordPiece& piece = pieces.pieces[q];
    const double d = piece.width();
    const DistanceProfile D = pieceDistance(frame, piece, shift);
    // int_0^d u^j T_2(D0 + slope u) du, j = 0, 1, at the near and far facet: the closed form
    // needs T_4, the ladder's top.
    const std::array<double, 2> nearM = segmentMoments<1>(ladder, 2, D.start, D.slope, d);
    const std::array<double, 2> farM =
        segmentMoments<1>(ladder, 2, D.start + thickness1, D.slope, d);
    const geometry::ChordWeights w = geometry::chordWeights(piece);
    energy -= w.area({nearM[0] - farM[0], nearM[1] - farM[1], 0.0}) / frame.cosHalf;
  }
  return energy;
}

}  // namespace claydem::physics
