// Quantities with units at the input boundary (SPEC 1). One table lists every unit name
// with its dimension and its value in internal units (physics/units.hpp); parsing looks the
// unit up there, so "3 K" given for a pressure is named as a temperature rather than as an
// unknown unit.
//
// Unit names are case-sensitive ("mJ" is a millijoule, "mj" is unknown, "MJ" is not
// accepted). Micro is spelled "u", the micro sign U+00B5 or the Greek letter U+03BC.
#include "physics/unit_parse.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include "physics/units.hpp"

namespace claydem::physics {
namespace {

struct UnitRow {
  std::string_view name;
  Dimension dimension;
  double factor;  // internal units per 1 of this unit
};

// 10^n, correctly rounded for |n| <= 22 (powers of ten up to 1e22 are exact doubles).
constexpr double powerOfTen(int n) {
  double p = 1.0;
  for (int i = 0; i < (n < 0 ? -n : n); ++i) p *= 10.0;
  return n < 0 ? 1.0 / p : p;
}

// base * 10^exponent for a base that is a power of ten, without the rounding of the product
// (1e-21 * 1e21 is 0.9999999999999999): "zJ" and "ag" are then exactly 1 internal unit.
constexpr double prefixed(double base, int exponent) {
  for (int k = -22; k <= 22; ++k) {
    if (powerOfTen(k) == base) return powerOfTen(k + exponent);
  }
  return base * powerOfTen(exponent);
}
static_assert(prefixed(units::kKilogram, -21) == 1.0 && prefixed(units::kJoule, -21) == 1.0);
static_assert(prefixed(units::kJoule, -18) == 1e3 && prefixed(units::kSecond, -15) == 1e-6);

constexpr double kElectronVolt = units::kElementaryChargeSI * units::kJoule;  // zJ
constexpr double kMinute = 60.0 * units::kSecond;
constexpr double kHour = 3600.0 * units::kSecond;

// Every accepted unit. Concentration factors are in mol/L (the returned unit).
constexpr auto kUnits = std::to_array<UnitRow>({
    {"m", Dimension::Length, units::kMetre},
    {"cm", Dimension::Length, prefixed(units::kMetre, -2)},
    {"mm", Dimension::Length, prefixed(units::kMetre, -3)},
    {"um", Dimension::Length, units::kMicrometre},
    {"\u00b5m", Dimension::Length, units::kMicrometre},
    {"\u03bcm", Dimension::Length, units::kMicrometre},
    {"nm", Dimension::Length, units::kNanometre},
    {"A", Dimension::Length, prefixed(units::kNanometre, -1)},
    {"\u00c5", Dimension::Length, prefixed(units::kNanometre, -1)},
    {"pm", Dimension::Length, prefixed(units::kNanometre, -3)},

    {"s", Dimension::Time, units::kSecond},
    {"ms", Dimension::Time, prefixed(units::kSecond, -3)},
    {"us", Dimension::Time, prefixed(units::kSecond, -6)},
    {"\u00b5s", Dimension::Time, prefixed(units::kSecond, -6)},
    {"\u03bcs", Dimension::Time, prefixed(units::kSecond, -6)},
    {"ns", Dimension::Time, prefixed(units::kSecond, -9)},
    {"ps", Dimension::Time, prefixed(units::kSecond, -12)},
    {"fs", Dimension::Time, prefixed(units::kSecond, -15)},
    {"min", Dimension::Time, kMinute},
    {"h", Dimension::Time, kHour},

    {"kg", Dimension::Mass, units::kKilogram},
    {"g", Dimension::Mass, prefixed(units::kKilogram, -3)},
    {"mg", Dimension::Mass, prefixed(units::kKilogram, -6)},
    {"ug", Dimension::Mass, prefixed(units::kKilogram, -9)},
    {"\u00b5g", Dimension::Mass, prefixed(units::kKilogram, -9)},
    {"\u03bcg", Dimension::Mass, prefixed(units::kKilogram, -9)},
    {"ng", Dimension::Mass, prefixed(units::kKilogram, -12)},
    {"pg", Dimension::Mass, prefixed(units::kKilogram, -15)},
    {"fg", Dimension::Mass, prefixed(units::kKilogram, -18)},
    {"ag", Dimension::Mass, prefixed(units::kKilogram, -21)},

    {"N", Dimension::Force, units::kNewton},
    {"mN", Dimension::Force, prefixed(units::kNewton, -3)},
    {"uN", Dimension::Force, prefixed(units::kNewton, -6)},
    {"\u00b5N", Dimension::Force, prefixed(units::kNewton, -6)},
    {"\u03bcN", Dimension::Force, prefixed(units::kNewton, -6)},
    {"nN", Dimension::Force, prefixed(units::kNewton, -9)},
    {"pN", Dimension::Force, prefixed(units::kNewton, -12)},
    {"fN", Dimension::Force, prefixed(units::kNewton, -15)},

    {"J", Dimension::Energy, units::kJoule},
    {"mJ", Dimension::Energy, prefixed(units::kJoule, -3)},
    {"uJ", Dimension::Energy, prefixed(units::kJoule, -6)},
    {"\u00b5J", Dimension::Energy, prefixed(units::kJoule, -6)},
    {"\u03bcJ", Dimension::Energy, prefixed(units::kJoule, -6)},
    {"nJ", Dimension::Energy, prefixed(units::kJoule, -9)},
    {"pJ", Dimension::Energy, prefixed(units::kJoule, -12)},
    {"fJ", Dimension::Energy, prefixed(units::kJoule, -15)},
    {"aJ", Dimension::Energy, prefixed(units::kJoule, -18)},
    {"zJ", Dimension::Energy, prefixed(units::kJoule, -21)},
    {"eV", Dimension::Energy, kElectronVolt},

    {"Pa", Dimension::Pressure, units::kPascal},
    {"kPa", Dimension::Pressure, prefixed(units::kPascal, 3)},
    {"MPa", Dimension::Pressure, prefixed(units::kPascal, 6)},
    {"GPa", Dimension::Pressure, prefixed(units::kPascal, 9)},

    {"N/m", Dimension::Stiffness, units::kNewtonPerMetre},
    {"mN/m", Dimension::Stiffness, prefixed(units::kNewtonPerMetre, -3)},
    {"pN/nm", Dimension::Stiffness, 1.0},
    {"nN/nm", Dimension::Stiffness, 1e3},

    {"K", Dimension::Temperature, 1.0},

    {"mol/L", Dimension::Concentration, 1.0},
    {"mol/l", Dimension::Concentration, 1.0},
    {"M", Dimension::Concentration, 1.0},
    {"mmol/L", Dimension::Concentration, 1e-3},
    {"mmol/l", Dimension::Concentration, 1e-3},
    {"mM", Dimension::Concentration, 1e-3},
    {"mol/m^3", Dimension::Concentration, 1e-3},
    {"mol/m\u00b3", Dimension::Concentration, 1e-3},

    {"V", Dimension::Potential, 1.0},
    {"mV", Dimension::Potential, 1e-3},
    {"uV", Dimension::Potential, 1e-6},
    {"\u00b5V", Dimension::Potential, 1e-6},
    {"\u03bcV", Dimension::Potential, 1e-6},

    {"deg", Dimension::Angle, units::kDegree},
    {"\u00b0", Dimension::Angle, units::kDegree},
    {"rad", Dimension::Angle, units::kRadian},

    {"kg/m^3", Dimension::Density, units::kKgPerM3},
    {"kg/m\u00b3", Dimension::Density, units::kKgPerM3},
    {"g/cm^3", Dimension::Density, prefixed(units::kKgPerM3, 3)},
    {"g/cm\u00b3", Dimension::Density, prefixed(units::kKgPerM3, 3)},

    {"m/s", Dimension::Velocity, units::kMetre / units::kSecond},
    {"mm/s", Dimension::Velocity, prefixed(units::kMetre / units::kSecond, -3)},
    {"um/s", Dimension::Velocity, prefixed(units::kMetre / units::kSecond, -6)},
    {"\u00b5m/s", Dimension::Velocity, prefixed(units::kMetre / units::kSecond, -6)},
    {"nm/s", Dimension::Velocity, prefixed(units::kMetre / units::kSecond, -9)},
    {"nm/ns", Dimension::Velocity, 1.0},

    {"m/s^2", Dimension::Acceleration, units::kMetre / (units::kSecond * units::kSecond)},
    {"m/s\u00b2", Dimension::Acceleration, units::kMetre / (units::kSecond * units::kSecond)},
});

const UnitRow* findUnit(std::string_view name) {
  for (const UnitRow& row : kUnits) {
    if (row.name == name) return &row;
  }
  return nullptr;
}

// The internal value of one SI unit (what a bare number means); 0 where a bare number is
// refused.
double siFactor(Dimension dimension) {
  switch (dimension) {
    case Dimension::Dimensionless:
      return 1.0;
    case Dimension::Length:
      return units::kMetre;
    case Dimension::Time:
      return units::kSecond;
    case Dimension::Mass:
      return units::kKilogram;
    case Dimension::Force:
      return units::kNewton;
    case Dimension::Energy:
      return units::kJoule;
    case Dimension::Pressure:
      return units::kPascal;
    case Dimension::Stiffness:
      return units::kNewtonPerMetre;
    case Dimension::Temperature:
      return 1.0;
    case Dimension::Concentration:
      return 1e-3;  // mol/m^3 in mol/L
    case Dimension::Potential:
      return 1.0;
    case Dimension::Angle:
      return 0.0;
    case Dimension::Density:
      return units::kKgPerM3;
    case Dimension::Velocity:
      return units::kMetre / units::kSecond;
    case Dimension::Acceleration:
      return units::kMetre / (units::kSecond * units::kSecond);
  }
  return 0.0;
}

// "a length", "an angle", "a number".
std::string withArticle(Dimension dimension) {
  if (dimension == Dimension::Dimensionless) return "a number";
  const std::string name = toString(dimension);
  const bool vowel = name.find_first_of("aeiou") == 0;
  return (vowel ? "an " : "a ") + name;
}

std::string_view trim(std::string_view text) {
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

std::string quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  out += text;
  out += '"';
  return out;
}

}  // namespace

const char* toString(Dimension dimension) {
  switch (dimension) {
    case Dimension::Dimensionless:
      return "dimensionless number";
    case Dimension::Length:
      return "length";
    case Dimension::Time:
      return "time";
    case Dimension::Mass:
      return "mass";
    case Dimension::Force:
      return "force";
    case Dimension::Energy:
      return "energy";
    case Dimension::Pressure:
      return "pressure";
    case Dimension::Stiffness:
      return "stiffness";
    case Dimension::Temperature:
      return "temperature";
    case Dimension::Concentration:
      return "concentration";
    case Dimension::Potential:
      return "potential";
    case Dimension::Angle:
      return "angle";
    case Dimension::Density:
      return "density";
    case Dimension::Velocity:
      return "velocity";
    case Dimension::Acceleration:
      return "acceleration";
  }
  return "unknown dimension";
}

std::string describeExpected(Dimension dimension) {
  const char* example = "";
  switch (dimension) {
    case Dimension::Dimensionless:
      example = "0.5";
      break;
    case Dimension::Length:
      example = "40 nm";
      break;
    case Dimension::Time:
      example = "1 ns";
      break;
    case Dimension::Mass:
      example = "1 ag";
      break;
    case Dimension::Force:
      example = "1 pN";
      break;
    case Dimension::Energy:
      example = "1e-19 J";
      break;
    case Dimension::Pressure:
      example = "10 MPa";
      break;
    case Dimension::Stiffness:
      example = "60 N/m";
      break;
    case Dimension::Temperature:
      example = "293 K";
      break;
    case Dimension::Concentration:
      example = "0.16 mol/L";
      break;
    case Dimension::Potential:
      example = "200 mV";
      break;
    case Dimension::Angle:
      example = "10 deg";
      break;
    case Dimension::Density:
      example = "2650 kg/m^3";
      break;
    case Dimension::Velocity:
      example = "1 m/s";
      break;
    case Dimension::Acceleration:
      example = "9.81 m/s^2";
      break;
  }
  return withArticle(dimension) + ", e.g. " + quoted(example);
}

Result<double> parseQuantity(std::string_view text, Dimension dimension, double bareUnitFactor) {
  const std::string expected = " (expected " + describeExpected(dimension) + ")";
  const std::string_view body = trim(text);
  if (body.empty()) return Result<double>::failure("empty value" + expected);

  // std::from_chars refuses a leading '+'; accept it here.
  std::string_view digits = body;
  if (digits.front() == '+') digits.remove_prefix(1);
  double number = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
  if (error == std::errc::result_out_of_range) {
    return Result<double>::failure(quoted(body) + " is out of range" + expected);
  }
  if (error != std::errc() || (digits.data() != body.data() && (*digits.data() == '-'))) {
    return Result<double>::failure("not a number: " + quoted(body) + expected);
  }
  if (!std::isfinite(number)) {
    return Result<double>::failure(quoted(body) + " is not a finite number" + expected);
  }
  const std::string_view unit = trim(std::string_view(end, digits.data() + digits.size() - end));

  if (unit.empty()) {
    if (bareUnitFactor > 0) return Result<double>::success(number * bareUnitFactor);
    if (dimension == Dimension::Angle) {
      return Result<double>::failure("an angle needs a unit, e.g. \"10 deg\"");
    }
    return Result<double>::success(number * siFactor(dimension));
  }

  const UnitRow* row = findUnit(unit);
  if (row == nullptr) {
    if (dimension == Dimension::Dimensionless) {
      return Result<double>::failure("expected a bare number, got " + quoted(body));
    }
    return Result<double>::failure("unknown unit " + quoted(unit) + " for " +
                                   withArticle(dimension) + expected);
  }
  if (row->dimension != dimension) {
    return Result<double>::failure(quoted(body) + " is " + withArticle(row->dimension) +
                                   ", expected " + describeExpected(dimension));
  }
  const double value = number * row->factor;
  if (!std::isfinite(value)) {
    return Result<double>::failure(quoted(body) + " is out of range" + expected);
  }
  return Result<double>::success(value);
}

std::vector<std::pair<std::string_view, double>> unitsOf(Dimension dimension) {
  std::vector<std::pair<std::string_view, double>> out;
  for (const UnitRow& row : kUnits) {
    bool ascii = true;
    for (const char c : row.name) ascii = ascii && static_cast<unsigned char>(c) < 0x80;
    if (row.dimension == dimension && ascii) out.emplace_back(row.name, row.factor);
  }
  return out;
}

Result<double> lengthUnitFactor(std::string_view unit) {
  const std::string_view name = trim(unit);
  const UnitRow* row = findUnit(name);
  if (row == nullptr) {
    return Result<double>::failure("unknown length unit " + quoted(name) +
                                   " (expected one of m, cm, mm, um, nm, A, pm)");
  }
  if (row->dimension != Dimension::Length) {
    return Result<double>::failure(quoted(name) + " is " + withArticle(row->dimension) +
                                   " unit, expected a length unit, e.g. \"um\"");
  }
  return Result<double>::success(row->factor);
}

}  // namespace claydem::physics
