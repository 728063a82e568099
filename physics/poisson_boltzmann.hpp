// Mid-plane potential between two parallel plates at constant surface potential, from the
// Poisson-Boltzmann equation (paper Eq. 1-3 and Figure 2; SPEC 4):
//
//   zeta = integral from phi_m to phi0 of dphi / sqrt(2 (cosh phi - cosh phi_m)),
//
// with zeta = kappa h / 2 the normalised half-distance and phi = v e psi / (k T).
// For large zeta, phi_m -> 8 tanh(phi0 / 4) exp(-zeta).
//
// The double-layer pressure between the plates is 2 n k T c(zeta) with the dimensionless
// excess osmotic pressure c(zeta) = cosh phi_m(zeta) - 1. The exact integration over
// inclined facets (SPEC 3-4) needs c and its repeated tail integrals
//   T_0 = c,   T_k(zeta) = integral from zeta to infinity of T_{k-1}(u) du   (k = 1, 2, 3),
// so that for a polynomial weight w of degree <= 2 (a cubic would need T_4),
//   integral_a^b w(u) c(u) du = sum_k [w^(k)(a) T_{k+1}(a) - w^(k)(b) T_{k+1}(b)].
// All T_k are positive, decreasing and bounded, so differences do not grow with zeta.
#pragma once

#include <array>
#include <vector>

namespace claydem::physics {

class PoissonBoltzmannTable {
 public:
  static constexpr int kTailOrders = 4;  // T_0 .. T_3

  // Tabulates once for a surface potential phi0 in [0, 40]. Throws std::invalid_argument
  // outside that range (or for a non-finite phi0). phi0 = 0 (no surface charge) gives the
  // trivial table: phi_m = c = T_k = 0 everywhere. Construction costs well under 100 ms.
  explicit PoissonBoltzmannTable(double phi0);

  double phi0() const { return phi0_; }

  // phi_m(zeta) for zeta >= 0 (negative zeta is treated as 0; phi_m(0) = phi0 exactly).
  // Relative error < 1e-6 required (target 1e-9) for 0 < zeta < 30 and phi0 <= 12;
  // measured < 2e-12 for phi0 in [0.5, 40]. The asymptote beyond the table.
  double midplanePotential(double zeta) const;
  // c(zeta) = cosh phi_m(zeta) - 1 (measured relative error < 2e-11), interpolated
  // directly, so it equals tails(zeta)[0].
  double excessPressure(double zeta) const;
  // {T_0, T_1, T_2, T_3}(zeta); O(1) lookup, no transcendental calls inside the table
  // (~20 ns). Measured relative error < 1e-11. Negative zeta is treated as 0.
  std::array<double, kTailOrders> tails(double zeta) const;

  // A zeta-interval length over which c varies smoothly enough that 8-point
  // Gauss-Legendre integration of c times a cubic is accurate to 1e-10 relative, for an
  // interval starting at zeta: about half the local scale of variation of c,
  // min(1, zeta + zeta*) / 2 with zeta* = 2 exp(-phi0 / 2). ("Relative" means relative to
  // the integral of |w| c for the cubic weight w.)
  double smoothScale(double zeta) const;

  // The table end: for zeta >= zetaMax() the closed forms phi_m = 8 tanh(phi0/4) e^-zeta,
  // c = phi_m^2/2 + phi_m^4/24 (and their exact tail integrals) are used; their relative
  // error there, O(zeta e^(-2 zeta)) (the next term is -4 tanh^2(phi0/4) zeta e^(-2 zeta)),
  // is below double rounding.
  double zetaMax() const { return zetaMax_; }

 private:
  // Implementation detail: piecewise-uniform grids in zeta. Segment 0 covers [0, b] with
  // b = 2^-m <= zeta*; then one segment per octave [b 2^j, b 2^(j+1)] up to zeta = 2 (the
  // octave is read from the exponent bits of zeta), then a uniform segment up to zetaMax.
  // Quintic Hermite interpolation from values, first and second derivatives at the nodes.
  struct Segment {
    double zetaBegin, step, inverseStep;
    int firstNode, cellCount;
  };
  struct Node {
    std::array<double, 3> logPhi;  // ln phi_m, d/dzeta, d^2/dzeta^2
    // {c'', -c', T_0 = c, T_1, T_2, T_3}: with T_{-1} = -c' and T_{-2} = c'', every T_k
    // (k = 0..3) has T_k' = -T_{k-1} and T_k'' = T_{k-2}, read from this one array.
    std::array<double, kTailOrders + 2> tail;
  };
  struct Location {
    const Node* node;  // the left node of the cell
    double t, step;    // position in the cell in [0, 1] and the cell width
  };
  Location locate(double zeta) const;  // for 0 <= zeta < zetaMax_

  double phi0_;
  double asymptoteAmplitude_ = 0;  // 8 tanh(phi0 / 4)
  double zetaStar_ = 0;            // 2 exp(-phi0 / 2), the scale of c near zeta = 0
  double geometricBegin_ = 0;      // b = 2^firstOctaveExponent_
  double geometricEnd_ = 0;        // 2
  int firstOctaveExponent_ = 0;    // -m
  double zetaMax_ = 0;
  std::vector<Segment> segments_;
  std::vector<Node> nodes_;
};

// Reference solutions (slow; used to build the table and by the tests).
// zeta(phi_m) by the defining integral, computed to ~1e-13 relative.
double zetaOfMidplanePotential(double phiM, double phi0);
// zeta and its first two derivatives with respect to s = ln phi_m (for 0 < phiM < phi0),
// from the same quadrature; the table takes d ln phi_m / dzeta = 1 / dZeta and
// d^2 ln phi_m / dzeta^2 = -d2Zeta / dZeta^3 from it.
struct ZetaDerivatives {
  double zeta;    // zeta(phi_m)
  double dZeta;   // d zeta / d ln phi_m (< 0)
  double d2Zeta;  // d^2 zeta / d (ln phi_m)^2
};
ZetaDerivatives zetaOfMidplanePotentialWithDerivatives(double phiM, double phi0);
// phi_m(zeta) by solving zetaOfMidplanePotential(phi_m) = zeta.
double solveMidplanePotential(double zeta, double phi0);

}  // namespace claydem::physics
