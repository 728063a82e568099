// physics/unit_parse: every unit kind converts to internal units (physics/units.hpp), bare
// numbers mean SI, angles need a unit, and each kind of error has its exact message.
#include "physics/unit_parse.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "physics/units.hpp"

namespace claydem::physics {
namespace {

double parse(std::string_view text, Dimension dimension, double bareUnitFactor = 0.0) {
  const Result<double> result = parseQuantity(text, dimension, bareUnitFactor);
  EXPECT_TRUE(result.ok()) << text << ": " << result.error();
  return result.ok() ? result.value() : -12345.0;
}

std::string errorOf(std::string_view text, Dimension dimension, double bareUnitFactor = 0.0) {
  const Result<double> result = parseQuantity(text, dimension, bareUnitFactor);
  EXPECT_FALSE(result.ok()) << text << " parsed as " << (result.ok() ? result.value() : 0.0);
  return result.ok() ? std::string() : result.error();
}

TEST(UnitParse, Lengths) {
  EXPECT_DOUBLE_EQ(parse("40 nm", Dimension::Length), 40.0);
  EXPECT_DOUBLE_EQ(parse("40nm", Dimension::Length), 40.0);
  EXPECT_DOUBLE_EQ(parse("0.9 um", Dimension::Length), 900.0);
  EXPECT_DOUBLE_EQ(parse("0.9 \u00b5m", Dimension::Length), 900.0);  // micro sign
  EXPECT_DOUBLE_EQ(parse("0.9 \u03bcm", Dimension::Length), 900.0);  // Greek mu
  EXPECT_DOUBLE_EQ(parse("2 mm", Dimension::Length), 2e6);
  EXPECT_DOUBLE_EQ(parse("3 cm", Dimension::Length), 3e7);
  EXPECT_DOUBLE_EQ(parse("1 m", Dimension::Length), 1e9);
  EXPECT_DOUBLE_EQ(parse("5 A", Dimension::Length), 0.5);
  EXPECT_DOUBLE_EQ(parse("250 pm", Dimension::Length), 0.25);
  EXPECT_DOUBLE_EQ(parse("4e-8", Dimension::Length), 40.0);  // bare = metres
  EXPECT_DOUBLE_EQ(parse("  1.5E+1 nm  ", Dimension::Length), 15.0);
  EXPECT_DOUBLE_EQ(parse("+2 nm", Dimension::Length), 2.0);
  EXPECT_DOUBLE_EQ(parse("-0.5 nm", Dimension::Length), -0.5);
  EXPECT_DOUBLE_EQ(parse(".5 nm", Dimension::Length), 0.5);
}

TEST(UnitParse, TimeMassForceEnergy) {
  EXPECT_DOUBLE_EQ(parse("1 s", Dimension::Time), 1e9);
  EXPECT_DOUBLE_EQ(parse("2 ms", Dimension::Time), 2e6);
  EXPECT_DOUBLE_EQ(parse("3 us", Dimension::Time), 3e3);
  EXPECT_DOUBLE_EQ(parse("4 ns", Dimension::Time), 4.0);
  EXPECT_DOUBLE_EQ(parse("5 ps", Dimension::Time), 5e-3);
  EXPECT_DOUBLE_EQ(parse("6 fs", Dimension::Time), 6e-6);
  EXPECT_DOUBLE_EQ(parse("1 min", Dimension::Time), 60e9);
  EXPECT_DOUBLE_EQ(parse("1 h", Dimension::Time), 3600e9);
  EXPECT_DOUBLE_EQ(parse("1e-9", Dimension::Time), 1.0);

  EXPECT_DOUBLE_EQ(parse("1 kg", Dimension::Mass), 1e21);
  EXPECT_DOUBLE_EQ(parse("1 g", Dimension::Mass), 1e18);
  EXPECT_DOUBLE_EQ(parse("1 fg", Dimension::Mass), 1e3);
  EXPECT_DOUBLE_EQ(parse("7 ag", Dimension::Mass), 7.0);
  EXPECT_DOUBLE_EQ(parse("1e-21", Dimension::Mass), 1.0);

  EXPECT_DOUBLE_EQ(parse("1 N", Dimension::Force), 1e12);
  EXPECT_DOUBLE_EQ(parse("3 nN", Dimension::Force), 3e3);
  EXPECT_DOUBLE_EQ(parse("3 pN", Dimension::Force), 3.0);
  EXPECT_DOUBLE_EQ(parse("1e-12", Dimension::Force), 1.0);

  EXPECT_DOUBLE_EQ(parse("1e-19 J", Dimension::Energy), 100.0);
  EXPECT_DOUBLE_EQ(parse("1e-19", Dimension::Energy), 100.0);
  EXPECT_DOUBLE_EQ(parse("4 zJ", Dimension::Energy), 4.0);
  EXPECT_DOUBLE_EQ(parse("2 aJ", Dimension::Energy), 2e3);
  // prefixes that land on the internal unit are exact, not 0.9999999999999999
  EXPECT_EQ(parse("1 zJ", Dimension::Energy), 1.0);
  EXPECT_EQ(parse("22.1 zJ", Dimension::Energy), 22.1);
  EXPECT_EQ(parse("1 aJ", Dimension::Energy), 1e3);
  EXPECT_EQ(parse("1 ag", Dimension::Mass), 1.0);
  EXPECT_EQ(parse("1 fs", Dimension::Time), 1e-6);
  EXPECT_EQ(parse("1 nN", Dimension::Force), 1e3);
  EXPECT_DOUBLE_EQ(parse("1 eV", Dimension::Energy), 160.2176634);  // 1.602e-19 J
}

TEST(UnitParse, PressureStiffnessTemperaturePotential) {
  EXPECT_DOUBLE_EQ(parse("10 MPa", Dimension::Pressure), 10.0);
  EXPECT_DOUBLE_EQ(parse("100 kPa", Dimension::Pressure), 0.1);
  EXPECT_DOUBLE_EQ(parse("70 GPa", Dimension::Pressure), 7e4);
  EXPECT_DOUBLE_EQ(parse("5 Pa", Dimension::Pressure), 5e-6);
  EXPECT_DOUBLE_EQ(parse("1e6", Dimension::Pressure), 1.0);

  EXPECT_DOUBLE_EQ(parse("60 N/m", Dimension::Stiffness), 6e4);
  EXPECT_DOUBLE_EQ(parse("60", Dimension::Stiffness), 6e4);
  EXPECT_DOUBLE_EQ(parse("2 pN/nm", Dimension::Stiffness), 2.0);
  EXPECT_DOUBLE_EQ(parse("2 mN/m", Dimension::Stiffness), 2.0);
  EXPECT_DOUBLE_EQ(parse("2 nN/nm", Dimension::Stiffness), 2e3);

  EXPECT_DOUBLE_EQ(parse("293 K", Dimension::Temperature), 293.0);
  EXPECT_DOUBLE_EQ(parse("300", Dimension::Temperature), 300.0);

  EXPECT_DOUBLE_EQ(parse("200 mV", Dimension::Potential), 0.2);
  EXPECT_DOUBLE_EQ(parse("0.1 V", Dimension::Potential), 0.1);
  EXPECT_DOUBLE_EQ(parse("50 uV", Dimension::Potential), 5e-5);
  EXPECT_DOUBLE_EQ(parse("0.2", Dimension::Potential), 0.2);
}

TEST(UnitParse, ConcentrationIsReturnedInMolPerLitre) {
  EXPECT_DOUBLE_EQ(parse("0.16 mol/L", Dimension::Concentration), 0.16);
  EXPECT_DOUBLE_EQ(parse("0.16 M", Dimension::Concentration), 0.16);
  EXPECT_DOUBLE_EQ(parse("160 mM", Dimension::Concentration), 0.16);
  EXPECT_DOUBLE_EQ(parse("160 mmol/L", Dimension::Concentration), 0.16);
  EXPECT_DOUBLE_EQ(parse("160 mol/m^3", Dimension::Concentration), 0.16);
  EXPECT_DOUBLE_EQ(parse("160 mol/m\u00b3", Dimension::Concentration), 0.16);
  EXPECT_DOUBLE_EQ(parse("160", Dimension::Concentration), 0.16);  // bare = mol/m^3 (SI)
}

TEST(UnitParse, AnglesNeedAUnitUnlessTheKeySaysIt) {
  EXPECT_DOUBLE_EQ(parse("90 deg", Dimension::Angle), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(parse("10deg", Dimension::Angle), 10 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(parse("1.5 rad", Dimension::Angle), 1.5);
  EXPECT_DOUBLE_EQ(parse("45 \u00b0", Dimension::Angle), std::numbers::pi / 4);
  EXPECT_EQ(errorOf("10", Dimension::Angle), "an angle needs a unit, e.g. \"10 deg\"");
  // theta_deg: a bare number is in degrees; a unit is still honoured.
  EXPECT_DOUBLE_EQ(parse("30", Dimension::Angle, units::kDegree), 30 * units::kDegree);
  EXPECT_DOUBLE_EQ(parse("0.5 rad", Dimension::Angle, units::kDegree), 0.5);
  // gap_nm: bare nanometres.
  EXPECT_DOUBLE_EQ(parse("2.5", Dimension::Length, units::kNanometre), 2.5);
  EXPECT_DOUBLE_EQ(parse("0.002 um", Dimension::Length, units::kNanometre), 2.0);
}

TEST(UnitParse, DensityVelocityAccelerationDimensionless) {
  EXPECT_DOUBLE_EQ(parse("2650 kg/m^3", Dimension::Density), 2.65e-3);
  EXPECT_DOUBLE_EQ(parse("2.65 g/cm^3", Dimension::Density), 2.65e-3);
  EXPECT_DOUBLE_EQ(parse("2650", Dimension::Density), 2.65e-3);
  EXPECT_DOUBLE_EQ(parse("3 m/s", Dimension::Velocity), 3.0);
  EXPECT_DOUBLE_EQ(parse("3 mm/s", Dimension::Velocity), 3e-3);
  EXPECT_DOUBLE_EQ(parse("3 nm/ns", Dimension::Velocity), 3.0);
  EXPECT_DOUBLE_EQ(parse("9.81 m/s^2", Dimension::Acceleration), 9.81e-9);
  EXPECT_DOUBLE_EQ(parse("9.81", Dimension::Acceleration), 9.81e-9);
  EXPECT_DOUBLE_EQ(parse("0.5", Dimension::Dimensionless), 0.5);
  EXPECT_DOUBLE_EQ(parse("80.1", Dimension::Dimensionless), 80.1);
}

TEST(UnitParse, UnknownUnit) {
  EXPECT_EQ(errorOf("3 mj", Dimension::Length),
            "unknown unit \"mj\" for a length (expected a length, e.g. \"40 nm\")");
  EXPECT_EQ(errorOf("3 furlongs", Dimension::Angle),
            "unknown unit \"furlongs\" for an angle (expected an angle, e.g. \"10 deg\")");
  EXPECT_EQ(errorOf("1 MJ", Dimension::Energy),  // units are case-sensitive
            "unknown unit \"MJ\" for an energy (expected an energy, e.g. \"1e-19 J\")");
}

TEST(UnitParse, WrongKind) {
  EXPECT_EQ(errorOf("3 K", Dimension::Pressure),
            "\"3 K\" is a temperature, expected a pressure, e.g. \"10 MPa\"");
  EXPECT_EQ(errorOf("10 deg", Dimension::Length),
            "\"10 deg\" is an angle, expected a length, e.g. \"40 nm\"");
  EXPECT_EQ(errorOf("1 nm", Dimension::Dimensionless),
            "\"1 nm\" is a length, expected a number, e.g. \"0.5\"");
  EXPECT_EQ(errorOf("1 xyz", Dimension::Dimensionless), "expected a bare number, got \"1 xyz\"");
}

TEST(UnitParse, MalformedNumbers) {
  EXPECT_EQ(errorOf("", Dimension::Length), "empty value (expected a length, e.g. \"40 nm\")");
  EXPECT_EQ(errorOf("   ", Dimension::Temperature),
            "empty value (expected a temperature, e.g. \"293 K\")");
  EXPECT_EQ(errorOf("nm", Dimension::Length),
            "not a number: \"nm\" (expected a length, e.g. \"40 nm\")");
  EXPECT_EQ(errorOf("+-3 nm", Dimension::Length),
            "not a number: \"+-3 nm\" (expected a length, e.g. \"40 nm\")");
  EXPECT_EQ(errorOf("nan nm", Dimension::Length),
            "\"nan nm\" is not a finite number (expected a length, e.g. \"40 nm\")");
  EXPECT_EQ(errorOf("inf", Dimension::Pressure),
            "\"inf\" is not a finite number (expected a pressure, e.g. \"10 MPa\")");
  EXPECT_EQ(errorOf("1e400 nm", Dimension::Length),
            "\"1e400 nm\" is out of range (expected a length, e.g. \"40 nm\")");
  EXPECT_EQ(errorOf("1e300 m", Dimension::Length),  // finite in m, not in nm
            "\"1e300 m\" is out of range (expected a length, e.g. \"40 nm\")");
}

TEST(UnitParse, LengthUnitFactor) {
  ASSERT_TRUE(lengthUnitFactor("um").ok());
  EXPECT_DOUBLE_EQ(lengthUnitFactor("um").value(), 1e3);
  EXPECT_DOUBLE_EQ(lengthUnitFactor("\u00b5m").value(), 1e3);
  EXPECT_DOUBLE_EQ(lengthUnitFactor("nm").value(), 1.0);
  EXPECT_DOUBLE_EQ(lengthUnitFactor("m").value(), 1e9);
  EXPECT_EQ(lengthUnitFactor("mj").error(),
            "unknown length unit \"mj\" (expected one of m, cm, mm, um, nm, A, pm)");
  EXPECT_EQ(lengthUnitFactor("K").error(),
            "\"K\" is a temperature unit, expected a length unit, e.g. \"um\"");
}

TEST(UnitParse, DescribeExpected) {
  EXPECT_EQ(describeExpected(Dimension::Length), "a length, e.g. \"40 nm\"");
  EXPECT_EQ(describeExpected(Dimension::Pressure), "a pressure, e.g. \"10 MPa\"");
  EXPECT_EQ(describeExpected(Dimension::Angle), "an angle, e.g. \"10 deg\"");
  EXPECT_EQ(describeExpected(Dimension::Concentration), "a concentration, e.g. \"0.16 mol/L\"");
  EXPECT_STREQ(toString(Dimension::Stiffness), "stiffness");
}

// The units of a dimension, for writing a value back in whichever of them holds it exactly.
TEST(UnitsOf, EveryAsciiUnitOfTheDimensionWithItsFactor) {
  const auto densities = unitsOf(Dimension::Density);
  ASSERT_EQ(densities.size(), 2u);  // kg/m^3 and g/cm^3 (the superscript spellings left out)
  EXPECT_EQ(densities[0].first, "kg/m^3");
  EXPECT_EQ(densities[1].first, "g/cm^3");
  for (const auto& [name, factor] : unitsOf(Dimension::Length)) {
    const Result<double> one = parseQuantity("1 " + std::string(name), Dimension::Length);
    ASSERT_TRUE(one.ok()) << name;
    EXPECT_EQ(one.value(), factor) << name;
  }
  EXPECT_TRUE(unitsOf(Dimension::Dimensionless).empty());
}

}  // namespace
}  // namespace claydem::physics
