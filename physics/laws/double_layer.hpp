// Double-layer repulsion between the facing facets of two platelets (paper Eq. 1-5;
// SPEC 3, 4).
//
// Over the overlap I of the facets' mid-plane projections, two parallel plates at local
// separation h repel with the pressure 2 n k T [cosh phi_m(kappa h / 2) - 1] (Eq. 1), along
// the mid-plane normal z on platelet 1, acting at points of the mid-plane. h(x) is linear
// across I (geometry/pair_frame.hpp); below the mechanical cut-off gap every separation is
// increased by the shift delta = d_m - d_n (SPEC 7).
//   bands: the paper's N_x equal bands, band i at h(x_i) with its exact area a_i, acting at
//          its area centroid (Eq. 4-5).
//   exact: the N_x -> infinity limit, integral of the pressure over I with its exact first
//          moment, in closed form per chord piece (physics/ladder_integral.hpp).
#pragma once

#include <array>

#include "geometry/bands.hpp"
#include "geometry/pair_frame.hpp"
#include "physics/medium.hpp"
#include "physics/wrench.hpp"

namespace claydem::physics {

// The ladder (physics/ladder_integral.hpp) of the double-layer pressure in h [nm]:
// T_k(h) = 2 n k T (2 / kappa)^k T_k^zeta(kappa h / 2), pressure in MPa = pN/nm^2.
class DoubleLayerLadder {
 public:
  static constexpr int kMaxLevel = 3;
  // Tabulated levels carry ~1e-11 interpolation errors: closed form only where r >= 1.
  static constexpr double kClosedFormAbove = 1.0;

  explicit DoubleLayerLadder(const Medium& medium)
      : table_(&medium.poissonBoltzmann()),
        halfKappa_(0.5 * medium.debyeKappa()),
        lengthScale_(2.0 / medium.debyeKappa()),
        pressureScale_(medium.pressureScale()) {}

  double value(int level, double h) const;
  std::array<double, kMaxLevel + 1> levels(double h) const;
  double smoothLength(double h) const;
  // 1 / kappa [nm].
  double debyeLength() const { return 0.5 * lengthScale_; }
  // The pressure 2 n k T [cosh phi_m - 1] at separation h [MPa].
  double pressure(double h) const;

 private:
  const PoissonBoltzmannTable* table_;
  double halfKappa_;      // kappa / 2 [1/nm]
  double lengthScale_;    // 2 / kappa [nm]
  double pressureScale_;  // 2 n k T [MPa]
};

// Both return the force on platelet 1 with its moment about frame.origin.
Wrench doubleLayerExact(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        const DoubleLayerLadder& ladder, double shift);
Wrench doubleLayerBands(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        int bands, const DoubleLayerLadder& ladder, double shift);

// The Derjaguin free energy of the same overlap [pN nm = zJ]: int_I W(h + shift) dA, with
// W(h) = T_1(h) = int_h^inf p, the energy per unit area of two parallel plates at
// separation h. Shifting platelet 1 along z by s adds s to every h over the same I, so
// -dE/ds is exactly doubleLayerExact's force; sliding or turning changes I and h(x) as well,
// which the force above leaves out (interaction.colloid_forces: energy_gradient).
double doubleLayerEnergy(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                         const DoubleLayerLadder& ladder, double shift);

}  // namespace claydem::physics
