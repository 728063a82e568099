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
// so that for a polynomial weight w,
//   integral_a^b w(u) c(u) du = sum_k [w^(k)(a) T_{k+1}(a) - w^(k)(b) T_{k+1}(b)].
// All T_k are positive, decreasing and bounded, so differences do not grow with zeta.
#pragma once

#include <array>
#include <vector>

namespace claydem::physics {

class PoissonBoltzmannTable {
 public:
  static constexpr int kTailOrders = 4;  // T_0 .. T_3

  // Tabulates once for a surface potential phi0 in (0, 40]. Throws std::invalid_argument
  // outside that range. Construction costs well under 100 ms.
  explicit PoissonBoltzmannTable(double phi0);

  double phi0() const { return phi0_; }

  // phi_m(zeta) for zeta >= 0 (negative zeta is treated as 0). Relative error < 1e-6
  // (target 1e-9) for 0 < zeta < 30 and phi0 <= 12; the asymptote beyond the table.
  double midplanePotential(double zeta) const;
  // c(zeta) = cosh phi_m(zeta) - 1, same accuracy.
  double excessPressure(double zeta) const;
  // {T_0, T_1, T_2, T_3}(zeta); O(1) lookup, no transcendental calls inside the table.
  std::array<double, kTailOrders> tails(double zeta) const;

  // A zeta-interval length over which c varies smoothly enough that 8-point
  // Gauss-Legendre integration of c times a cubic is accurate to 1e-10 relative, for an
  // interval starting at zeta: about half the local scale of variation of c,
  // min(1, zeta + zeta*) / 2 with zeta* = 2 exp(-phi0 / 2).
  double smoothScale(double zeta) const;

 private:
  double phi0_;
  // Implementation detail: piecewise-uniform grids in zeta (finer near zeta = 0 where c
  // varies on the scale zeta*), cubic Hermite interpolation.
  struct Segment {
    double zetaBegin, step, inverseStep;
    int firstNode, nodeCount;
  };
  std::vector<Segment> segments_;
  std::vector<double> zetaNodes_;
  std::vector<double> logPhiNodes_, logPhiSlopes_;  // ln phi_m and its zeta-derivative
  std::vector<std::array<double, kTailOrders>> tailNodes_;
  std::vector<std::array<double, kTailOrders>> tailSlopes_;
  double zetaMax_ = 0;
};

// Reference solutions (slow; used to build the table and by the tests).
// zeta(phi_m) by the defining integral, computed to ~1e-13 relative.
double zetaOfMidplanePotential(double phiM, double phi0);
// phi_m(zeta) by solving zetaOfMidplanePotential(phi_m) = zeta.
double solveMidplanePotential(double zeta, double phi0);

}  // namespace claydem::physics
