// The internal unit system and the physical constants (SPEC 1, STYLE 6).
//
// Internal units (LAMMPS "units nano"): length nm, time ns, mass ag (1e-21 kg),
// temperature K. Derived: velocity m/s, force pN, energy zJ (1e-21 J), pressure and
// modulus MPa, stiffness pN/nm = mN/m, density ag/nm^3 = 1e6 kg/m^3, number density 1/nm^3.
// Platelets (40 nm thick, ~900 nm wide, gaps of 0.5-10 nm) then stay within 0.1-1e5, and
// Bullet's absolute GJK/EPA tolerances act on nanometres, not on 1e-9 m.
//
// Electric potentials are kept in volts: they only enter through phi0 = v e psi0 / (k T).
// Angles are radians inside the code; input angles always carry a unit (SPEC 1).
//
// Conversion happens only at the input/output boundary: multiply an SI value by the
// factor kX to get internal units, divide an internal value by it to get SI.
#pragma once

#include <numbers>

namespace claydem::units {

// Internal units per SI unit.
inline constexpr double kMetre = 1e9;
inline constexpr double kSecond = 1e9;
inline constexpr double kKilogram = 1e21;
inline constexpr double kNewton = kKilogram * kMetre / (kSecond * kSecond);  // 1e12: 1 pN internal
inline constexpr double kJoule = kNewton * kMetre;                           // 1e21: 1 zJ internal
inline constexpr double kPascal = kNewton / (kMetre * kMetre);               // 1e-6: 1 MPa internal
inline constexpr double kKgPerM3 = kKilogram / (kMetre * kMetre * kMetre);   // 1e-6
inline constexpr double kNewtonPerMetre = kNewton / kMetre;                  // 1e3
inline constexpr double kPerCubicMetre = 1.0 / (kMetre * kMetre * kMetre);   // 1e-27
inline constexpr double kNewtonMetre = kNewton * kMetre;                     // 1e21
inline constexpr double kRadian = 1.0;
inline constexpr double kDegree = std::numbers::pi / 180.0;

// Convenience units for reading and writing.
inline constexpr double kNanometre = 1.0;
inline constexpr double kMicrometre = 1e3;

// CODATA 2018 exact values, SI.
inline constexpr double kBoltzmannSI = 1.380649e-23;               // J/K
inline constexpr double kElementaryChargeSI = 1.602176634e-19;     // C
inline constexpr double kVacuumPermittivitySI = 8.8541878128e-12;  // F/m
inline constexpr double kAvogadro = 6.02214076e23;                 // 1/mol

// Internal-unit constants.
inline constexpr double kBoltzmann = kBoltzmannSI * kJoule;  // zJ/K (k T at 293 K = 4.045 zJ)

// Ion number density [1/nm^3] of a concentration c [mol/L]: n = c * 1000 * N_A (SPEC 1).
constexpr double ionDensityFromMolPerLitre(double molPerLitre) {
  return molPerLitre * 1000.0 * kAvogadro * kPerCubicMetre;
}

}  // namespace claydem::units
