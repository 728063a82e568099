// physics/medium: the derived quantities of the pore water (SPEC 1, 4; paper Table 1),
// each against a value computed here from the CODATA constants written out in SI, and
// the validation messages.
#include "physics/medium.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace claydem::physics {
namespace {

// SI, written out independently of units.hpp (CODATA 2018).
constexpr double kB = 1.380649e-23;         // J/K
constexpr double kE = 1.602176634e-19;      // C
constexpr double kEps0 = 8.8541878128e-12;  // F/m
constexpr double kNA = 6.02214076e23;       // 1/mol

// Debye length [nm] for a symmetric v:v electrolyte of c mol/L (SPEC 4, SI form).
double debyeLengthNm(double molPerLitre, double temperature, double permittivity, double valence) {
  const double n = molPerLitre * 1000.0 * kNA;  // 1/m^3 of each species
  const double kappa =
      std::sqrt(2.0 * n * valence * valence * kE * kE / (permittivity * kEps0 * kB * temperature));
  return 1e9 / kappa;
}

TEST(Medium, DebyeLengthAtThePaperConcentration) {
  const Medium medium(MediumParams::paperTable1(0.16));
  const double expected = debyeLengthNm(0.16, 293.0, 80.1, 1.0);
  EXPECT_NEAR(expected, 0.7616, 1e-4);  // hand value: lambda = 0.76 nm at 0.16 mol/L
  EXPECT_NEAR(medium.debyeLength(), expected, 1e-12 * expected);
  EXPECT_NEAR(medium.debyeKappaSi(), 1.0 / expected, 1e-12 / expected);
  EXPECT_EQ(medium.debyeKappa(), medium.debyeKappaSi());
  // Debye length scales as c^(-1/2), T^(1/2), eps^(1/2), 1/v.
  MediumParams p = MediumParams::paperTable1(0.0015);
  p.temperature = 310.0;
  p.relativePermittivity = 78.4;
  p.valence = 2.0;
  EXPECT_NEAR(Medium(p).debyeLength(), debyeLengthNm(0.0015, 310.0, 78.4, 2.0), 1e-11);
}

TEST(Medium, PaperEq3ConventionIsSqrtFourPiLarger) {
  MediumParams p = MediumParams::paperTable1(0.16);
  p.debyeConvention = DebyeConvention::PaperEq3;
  const Medium medium(p);
  EXPECT_NEAR(medium.debyeKappaPaperEq3() / medium.debyeKappaSi(), std::sqrt(4 * std::numbers::pi),
              1e-14);
  EXPECT_EQ(medium.debyeKappa(), medium.debyeKappaPaperEq3());
  EXPECT_NEAR(medium.debyeLength(),
              debyeLengthNm(0.16, 293.0, 80.1, 1.0) / std::sqrt(4 * std::numbers::pi), 1e-13);
  EXPECT_STREQ(toString(DebyeConvention::Si), "si");
  EXPECT_STREQ(toString(DebyeConvention::PaperEq3), "paper_eq3");
}

TEST(Medium, ThermalEnergySurfacePotentialAndPressureScale) {
  const Medium medium(MediumParams::paperTable1(0.16));
  EXPECT_NEAR(medium.kT(), kB * 293.0 * 1e21, 1e-14);  // zJ
  EXPECT_NEAR(medium.kT(), 4.045, 1e-3);
  const double phi0 = kE * 0.2 / (kB * 293.0);
  EXPECT_NEAR(medium.phi0(), phi0, 1e-14);
  EXPECT_NEAR(medium.phi0(), 7.92, 5e-3);  // SPEC 4: 200 mV -> 7.92 at 293 K
  EXPECT_EQ(medium.poissonBoltzmann().phi0(), medium.phi0());
  // 2 n k T in SI [Pa], then MPa: 2 * 0.16e3 N_A * k 293 = 0.7796 MPa.
  const double pressurePa = 2.0 * 0.16 * 1000.0 * kNA * kB * 293.0;
  EXPECT_NEAR(medium.pressureScale(), pressurePa * 1e-6, 1e-14);
  EXPECT_NEAR(medium.pressureScale(), 0.7796, 1e-4);
  EXPECT_NEAR(medium.concentrationMolPerLitre(), 0.16, 1e-15);
  EXPECT_EQ(medium.params().hamaker, 100.0);  // 1e-19 J in zJ
}

TEST(Medium, DefaultParametersAreTheTable1Medium) {
  const MediumParams defaults;
  const MediumParams table1 = MediumParams::paperTable1();
  EXPECT_EQ(defaults.ionDensity, table1.ionDensity);
  EXPECT_NEAR(table1.ionDensity, 0.16 * 1000.0 * kNA * 1e-27, 1e-16);  // 1/nm^3
  EXPECT_EQ(defaults.temperature, 293.0);
  EXPECT_EQ(defaults.surfacePotential, 0.2);
  EXPECT_EQ(defaults.relativePermittivity, 80.1);
  EXPECT_EQ(defaults.valence, 1.0);
  EXPECT_EQ(defaults.debyeConvention, DebyeConvention::Si);
  EXPECT_NO_THROW(Medium{defaults});
}

TEST(Medium, UnchargedSurfaceHasNoDoubleLayer) {
  MediumParams p = MediumParams::paperTable1(0.16);
  p.surfacePotential = 0.0;
  const Medium medium(p);
  EXPECT_EQ(medium.phi0(), 0.0);
  EXPECT_EQ(medium.poissonBoltzmann().excessPressure(0.1), 0.0);
}

// The message names the parameter and carries its value.
void expectRejected(const MediumParams& p, const std::string& name, const std::string& value) {
  try {
    const Medium medium(p);
    ADD_FAILURE() << "accepted " << name << " = " << value;
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(name + " = " + value), std::string::npos) << message;
  }
}

TEST(Medium, RejectsInvalidParametersNamingThem) {
  const MediumParams good = MediumParams::paperTable1(0.16);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto with = [&](auto change) {
    MediumParams p = good;
    change(p);
    return p;
  };
  expectRejected(with([](MediumParams& p) { p.temperature = -3; }), "temperature", "-3");
  expectRejected(with([](MediumParams& p) { p.temperature = 0; }), "temperature", "0");
  expectRejected(with([&](MediumParams& p) { p.temperature = nan; }), "temperature", "nan");
  expectRejected(with([](MediumParams& p) { p.ionDensity = 0; }), "ionDensity", "0");
  expectRejected(with([&](MediumParams& p) { p.ionDensity = inf; }), "ionDensity", "inf");
  expectRejected(with([](MediumParams& p) { p.valence = -1; }), "valence", "-1");
  expectRejected(with([](MediumParams& p) { p.relativePermittivity = 0; }), "relativePermittivity",
                 "0");
  expectRejected(with([](MediumParams& p) { p.hamaker = -100; }), "hamaker", "-100");
  expectRejected(with([](MediumParams& p) { p.surfacePotential = -0.05; }), "surfacePotential",
                 "-0.05");
  expectRejected(with([&](MediumParams& p) { p.surfacePotential = nan; }), "surfacePotential",
                 "nan");
  // 1.1 V at 293 K is phi0 = 43.6 > 40, the table's range.
  expectRejected(with([](MediumParams& p) { p.surfacePotential = 1.1; }), "surfacePotential",
                 "1.1");
  // 1.0 V is phi0 = 39.6: accepted.
  EXPECT_NO_THROW(Medium{with([](MediumParams& p) { p.surfacePotential = 1.0; })});
}

}  // namespace
}  // namespace claydem::physics
