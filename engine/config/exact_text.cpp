// Exact text of configured values (see exact_text.hpp).
#include "engine/config/exact_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "physics/units.hpp"

namespace claydem::engine {
namespace {

using physics::Dimension;

// UnitPreference::FirstListed keeps the first unit up to this many significant digits.
constexpr int kReadableDigits = 6;

struct Candidate {
  std::string text;
  int digits = 17;        // significant digits of the number
  bool readable = false;  // the number lies in [1, 1000)
};

bool readsBack(const std::string& text, double stored, const QuantityFormat& format) {
  const Result<double> parsed =
      physics::parseQuantity(text, format.dimension, format.bareUnitFactor);
  return parsed.ok() && format.stored(parsed.value()) == stored;
}

// The text of `stored` in `unit` with the fewest significant digits that reads back.
std::optional<Candidate> candidateIn(double stored, UnitChoice unit, const QuantityFormat& format) {
  const double inUnit = stored / unit.value;
  std::string suffix;  // appended, not " " + name: GCC 12 warns falsely (-Wrestrict) on that
  if (!unit.name.empty()) suffix.append(" ").append(unit.name);
  const bool readable = std::abs(inUnit) >= 1 && std::abs(inUnit) < 1000;
  char buffer[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, inUnit);
    // Re-printed in the shortest form: "200" rather than "%.1g"'s "2e+02".
    const std::string text = shortestText(std::strtod(buffer, nullptr)) + suffix;
    if (readsBack(text, stored, format)) return Candidate{text, digits, readable};
  }
  // The nearest doubles may read back where inUnit itself does not (unit value rounding).
  double down = inUnit, up = inUnit;
  for (int step = 0; step < 4; ++step) {
    down = std::nextafter(down, -INFINITY);
    up = std::nextafter(up, INFINITY);
    for (const double candidate : {down, up}) {
      const std::string text = shortestText(candidate) + suffix;
      if (readsBack(text, stored, format)) return Candidate{text, 17, readable};
    }
  }
  return std::nullopt;
}

std::optional<std::string> preferred(double stored, const QuantityFormat& format) {
  std::optional<Candidate> best;
  for (const UnitChoice& unit : format.units) {
    std::optional<Candidate> text = candidateIn(stored, unit, format);
    if (!text) continue;
    if (format.preference == UnitPreference::FirstListed) {
      if (text->digits <= kReadableDigits) return text->text;
      if (!best || text->digits < best->digits) best = std::move(text);
    } else if (!best || text->digits < best->digits ||
               (text->digits == best->digits && text->readable && !best->readable)) {
      best = std::move(text);
    }
  }
  if (best) return best->text;
  return std::nullopt;
}

}  // namespace

std::string shortestText(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::optional<std::string> exactTextIn(double stored, UnitChoice unit,
                                       const QuantityFormat& format) {
  if (std::optional<Candidate> text = candidateIn(stored, unit, format)) return text->text;
  return std::nullopt;
}

std::string exactText(double stored, const QuantityFormat& format) {
  if (format.units.empty()) return shortestText(stored);
  if (std::optional<std::string> text = preferred(stored, format)) return *std::move(text);
  // Other units of the dimension, their factors converted to stored units.
  for (const auto& [name, factor] : physics::unitsOf(format.dimension)) {
    if (std::optional<Candidate> text = candidateIn(stored, {format.stored(factor), name}, format))
      return text->text;
  }
  const UnitChoice& first = format.units.front();
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", stored / first.value);
  return first.name.empty() ? std::string(buffer)
                            : std::string(buffer) + " " + std::string(first.name);
}

std::string quantityText(double internal, Dimension dimension,
                         std::initializer_list<UnitChoice> units) {
  return exactText(internal, {dimension, std::span(units.begin(), units.size())});
}

std::string lengthText(double nm) {
  return quantityText(nm, Dimension::Length,
                      {{units::kNanometre, "nm"}, {units::kMicrometre, "um"}, {1e-3, "pm"}});
}

std::string pressureText(double mpa) {
  return quantityText(mpa, Dimension::Pressure, {{1.0, "MPa"}, {1e-3, "kPa"}, {1e-6, "Pa"}});
}

std::string angleText(double radians) {
  static constexpr UnitChoice kAngleUnits[] = {{units::kDegree, "deg"}, {1.0, "rad"}};
  return exactText(radians, {Dimension::Angle, kAngleUnits, UnitPreference::FirstListed});
}

}  // namespace claydem::engine
