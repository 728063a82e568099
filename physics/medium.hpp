// The pore water: electrolyte, surface potential and Hamaker constant (SPEC 1, 4, 5;
// paper Table 1). Derived quantities (Debye parameter, phi0, the pressure scale 2 n k T)
// come from one helper each and are computed once per medium.
#pragma once

#include <memory>
#include <string>

#include "physics/poisson_boltzmann.hpp"
#include "physics/units.hpp"

namespace claydem::physics {

enum class DebyeConvention {
  Si,        // kappa = sqrt(2 n v^2 e^2 / (eps eps0 k T)) (SI, the default)
  PaperEq3,  // the printed Eq. 3, sqrt(8 pi n e^2 v^2 / (eps eps0 k T)): sqrt(4 pi) times larger
};

const char* toString(DebyeConvention convention);

// Parameters in internal units (physics/units.hpp). Defaults: the paper's Table 1 with
// n = 0.16 mol/L.
struct MediumParams {
  double temperature = 293.0;                                  // T [K]
  double ionDensity = units::ionDensityFromMolPerLitre(0.16);  // n of each ion species [1/nm^3]
  double valence = 1.0;                                        // v, dimensionless
  double relativePermittivity = 80.1;                          // eps, dimensionless
  double surfacePotential = 0.2;  // psi0 [V] (kept in volts, SPEC 1 / units.hpp)
  double hamaker = 100.0;         // A [zJ] (1e-19 J)
  DebyeConvention debyeConvention = DebyeConvention::Si;

  static MediumParams paperTable1(double molPerLitre = 0.16);
};

class Medium {
 public:
  // Throws std::invalid_argument naming the parameter if one is non-finite or out of range
  // (T, n, eps, v, A must be > 0; psi0 >= 0 with phi0 <= 40).
  explicit Medium(const MediumParams& params);

  const MediumParams& params() const { return params_; }
  double kT() const { return kT_; }                        // [zJ]
  double debyeKappa() const { return kappa_; }             // kappa per the chosen convention [1/nm]
  double debyeLength() const { return 1.0 / kappa_; }      // [nm]
  double debyeKappaSi() const { return kappaSi_; }         // [1/nm]
  double debyeKappaPaperEq3() const { return kappaEq3_; }  // [1/nm]
  double phi0() const { return phi0_; }  // v e psi0 / (k T): 7.92 for 200 mV, 293 K
  double pressureScale() const { return pressureScale_; }  // 2 n k T [MPa = pN/nm^2]
  double concentrationMolPerLitre() const;                 // n back in mol/L, for reporting
  const PoissonBoltzmannTable& poissonBoltzmann() const { return *table_; }

 private:
  MediumParams params_;
  double kT_, kappa_, kappaSi_, kappaEq3_, phi0_, pressureScale_;
  std::shared_ptr<const PoissonBoltzmannTable> table_;
};

}  // namespace claydem::physics
