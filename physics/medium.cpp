// The pore water (SPEC 1, 4; paper Eq. 2-3, Table 1): validated parameters and the
// derived quantities k T, the Debye parameter (both conventions), phi0 and 2 n k T.
#include "physics/medium.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "physics/units.hpp"

namespace claydem::physics {
namespace {

constexpr double kMaxPhi0 = 40.0;  // the Poisson-Boltzmann table's range

[[noreturn]] void rejectParameter(const char* name, double value, const char* requirement) {
  std::ostringstream message;
  message << "invalid medium parameter " << name << " = " << value << ": " << requirement;
  throw std::invalid_argument(message.str());
}

void requirePositive(const char* name, double value, const char* unit) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream requirement;
    requirement << "must be finite and > 0" << unit;
    rejectParameter(name, value, requirement.str().c_str());
  }
}

// k T [zJ].
double thermalEnergy(const MediumParams& p) { return units::kBoltzmann * p.temperature; }

// kappa^2 = 2 n v^2 e^2 / (eps eps0 k T), evaluated in SI [1/m^2].
double debyeKappaSquaredSi(const MediumParams& p) {
  const double n = p.ionDensity / units::kPerCubicMetre;  // [1/m^3]
  const double charge = p.valence * units::kElementaryChargeSI;
  return 2.0 * n * charge * charge /
         (p.relativePermittivity * units::kVacuumPermittivitySI * units::kBoltzmannSI *
          p.temperature);
}

// Debye parameter [1/nm]: SPEC 4's SI form, and the printed Eq. 3,
// sqrt(8 pi n e^2 v^2 / (eps eps0 k T)), which is sqrt(4 pi) times larger (it mixes the
// Gaussian 4 pi into an SI formula).
double siDebyeKappa(const MediumParams& p) {
  return std::sqrt(debyeKappaSquaredSi(p)) / units::kMetre;
}
double paperEq3DebyeKappa(const MediumParams& p) {
  return std::sqrt(4.0 * std::numbers::pi * debyeKappaSquaredSi(p)) / units::kMetre;
}

// phi0 = v e psi0 / (k T), dimensionless (Eq. 2 at the surface).
double normalisedSurfacePotential(const MediumParams& p) {
  return p.valence * units::kElementaryChargeSI * p.surfacePotential /
         (units::kBoltzmannSI * p.temperature);
}

}  // namespace

const char* toString(DebyeConvention convention) {
  switch (convention) {
    case DebyeConvention::Si:
      return "si";
    case DebyeConvention::PaperEq3:
      return "paper_eq3";
  }
  return "unknown";
}

MediumParams MediumParams::paperTable1(double molPerLitre) {
  MediumParams p;
  p.temperature = 293.0;
  p.ionDensity = units::ionDensityFromMolPerLitre(molPerLitre);
  p.valence = 1.0;
  p.relativePermittivity = 80.1;
  p.surfacePotential = 0.2;
  p.hamaker = 100.0;
  p.debyeConvention = DebyeConvention::Si;
  return p;
}

Medium::Medium(const MediumParams& params) : params_(params) {
  requirePositive("temperature", params.temperature, " K");
  requirePositive("ionDensity", params.ionDensity, " 1/nm^3");
  requirePositive("valence", params.valence, "");
  requirePositive("relativePermittivity", params.relativePermittivity, "");
  requirePositive("hamaker", params.hamaker, " zJ");
  if (!(params.surfacePotential >= 0) || !std::isfinite(params.surfacePotential)) {
    rejectParameter("surfacePotential", params.surfacePotential, "must be finite and >= 0 V");
  }
  if (params.debyeConvention != DebyeConvention::Si &&
      params.debyeConvention != DebyeConvention::PaperEq3) {
    rejectParameter("debyeConvention", static_cast<double>(params.debyeConvention),
                    "must be si or paper_eq3");
  }
  phi0_ = normalisedSurfacePotential(params);
  if (!(phi0_ <= kMaxPhi0)) {
    std::ostringstream requirement;
    requirement << "gives phi0 = v e psi0 / (k T) = " << phi0_ << ", must be <= " << kMaxPhi0;
    rejectParameter("surfacePotential", params.surfacePotential, requirement.str().c_str());
  }
  kT_ = thermalEnergy(params);
  kappaSi_ = siDebyeKappa(params);
  kappaEq3_ = paperEq3DebyeKappa(params);
  kappa_ = params.debyeConvention == DebyeConvention::PaperEq3 ? kappaEq3_ : kappaSi_;
  pressureScale_ = 2.0 * params.ionDensity * kT_;  // [zJ/nm^3 = MPa]
  table_ = std::make_shared<const PoissonBoltzmannTable>(phi0_);
}

double Medium::concentrationMolPerLitre() const {
  return params_.ionDensity / units::ionDensityFromMolPerLitre(1.0);
}

}  // namespace claydem::physics
