// Quantities with units at the input boundary (SPEC 1): "40 nm", "0.16 mol/L", "200 mV",
// "10 MPa", "293 K", "1e-19 J", "60 N/m", "10 deg". A bare number means SI, except in keys
// whose name ends in a unit (theta_deg, gap_nm) and except angles, which must carry a
// unit. Unknown units, or a unit of the wrong kind, are errors. Values are returned in
// internal units (physics/units.hpp).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "geometry/result.hpp"

namespace claydem::physics {

enum class Dimension {
  Dimensionless,
  Length,         // internal nm;   SI m;  accepts m, cm, mm, um (and µm), nm, A (angstrom), pm
  Time,           // internal ns;   SI s;  s, ms, us, ns, ps, fs, min, h
  Mass,           // internal ag;   SI kg; kg, g, mg, ug, ng, pg, fg, ag
  Force,          // internal pN;   SI N;  N, mN, uN, nN, pN, fN
  Energy,         // internal zJ;   SI J;  J, mJ, uJ, nJ, pJ, fJ, aJ, zJ, eV
  Pressure,       // internal MPa;  SI Pa; Pa, kPa, MPa, GPa
  Stiffness,      // internal pN/nm; SI N/m; N/m, mN/m, pN/nm, nN/nm
  Temperature,    // internal K;    SI K;  K only
  Concentration,  // returned in mol/L; SI (bare) mol/m^3; mol/L, mmol/L, mol/m^3, M, mM
  Potential,      // internal V;    SI V;  V, mV, uV
  Angle,          // internal rad;  no SI default: deg or rad required
  Density,        // internal ag/nm^3; SI kg/m^3; kg/m^3, g/cm^3
  Velocity,       // internal m/s;  SI m/s; m/s, mm/s, um/s, nm/s, nm/ns
  Acceleration,   // internal nm/ns^2; SI m/s^2; m/s^2
};

const char* toString(Dimension dimension);
// A short example of a valid value, for error messages: "a length, e.g. \"40 nm\"".
std::string describeExpected(Dimension dimension);

// Parses "<number> <unit>" (the space is optional, "40nm" is accepted) or a bare number.
// For Dimension::Angle a bare number is refused unless bareUnitFactor says what it means.
// bareUnitFactor: for keys whose name ends in a unit (theta_deg, gap_nm), the internal
// value of 1 bare unit (units::kDegree, units::kNanometre); 0 means "bare = SI".
Result<double> parseQuantity(std::string_view text, Dimension dimension,
                             double bareUnitFactor = 0.0);

// The units parseQuantity accepts for `dimension` whose names are plain ASCII, in the
// table's order: {name, internal units per 1 of the unit}. Names point to static storage.
std::vector<std::pair<std::string_view, double>> unitsOf(Dimension dimension);

// Converts a length unit name ("um", "nm", "m", ...) to its internal value (nm per unit).
Result<double> lengthUnitFactor(std::string_view unit);

}  // namespace claydem::physics
