// Van der Waals attraction at small and moderate inclination (paper Eq. 6-11; SPEC 5).
//
// Platelet 1' is the part of platelet 1 between its two facet planes whose mid-plane
// projection lies in the overlap I; slab 2' is the infinite slab of thickness t2 under
// platelet 2's facing facet plane. Each volume element of platelet 1' is pulled along -n2
// with the density f(D) of physics/laws/van_der_waals_slab.hpp, D its distance from slab
// 2's plane plus the cut-off shift delta (SPEC 7).
//
// On the z-line through mid-plane point (x, y), D runs from D(x) = h(x) cos(theta/2) + delta
// at platelet 1's facing facet to D(x) + t1 at its far facet (both facet planes make the same
// angle theta/2 with z), so per unit mid-plane area the pull is
//   Phi(x) = [T_1(D) - T_1(D + t1)] / cos(theta/2)
//          = A / (6 pi cos(theta/2)) [D^-3 - (D + t1)^-3 - (D + t2)^-3 + (D + t1 + t2)^-3].
//   bands: the paper's scheme, band i as a prism of length l_i = a_i / w and the exact
//          x-integral over its width (the corrected Eq. 9: A l_i / (12 pi sin theta) times
//          the mixed second difference of g(d) = d^-2 - (d + t2)^-2 over the corners),
//          applied at the band centre halfway between platelet 1's facet planes (Eq. 11).
//   exact: the integral over all of platelet 1' with the chord l(x) of I, and its exact first
//          moment over the volume.
#pragma once

#include "geometry/bands.hpp"
#include "geometry/pair_frame.hpp"
#include "physics/laws/van_der_waals_slab.hpp"
#include "physics/wrench.hpp"

namespace claydem::physics {

// Both return the force on platelet 1 with its moment about frame.origin. `ladder` carries
// A and t2; t1 is platelet 1's thickness [nm].
Wrench vanDerWaalsExact(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        const VanDerWaalsSlabLadder& ladder, double thickness1, double shift);
Wrench vanDerWaalsBands(const geometry::PairFrame& frame, const geometry::ChordPieces& pieces,
                        int bands, const VanDerWaalsSlabLadder& ladder, double thickness1,
                        double shift);

// The energy of platelet 1' in the field of slab 2' [pN nm = zJ]: the integral over platelet
// 1' of u(D) = -T_1(D), the potential per unit volume whose gradient is f (Eq. 8). On the
// z-line through a point of I, D runs at the rate cos(theta/2) per unit z, so per unit
// mid-plane area it is -[T_2(D) - T_2(D + t1)] / cos(theta/2). Moving platelet 1 away from
// the slab along n2 by s adds s to every D over the same I, so -dE/ds is exactly
// vanDerWaalsExact's force; sliding or turning changes I and D(x) as well, which the force
// above leaves out (interaction.colloid_forces: energy_gradient).
double vanDerWaalsMidPlaneEnergy(const geometry::PairFrame& frame,
                                 const geometry::ChordPieces& pieces,
                                 const VanDerWaalsSlabLadder& ladder, double thickness1,
                                 double shift);

}  // namespace claydem::physics
