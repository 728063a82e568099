// Exact text of a configured value, for resolved.yaml (SPEC 12): every quantity is written in
// a readable unit ("0.16 mol/L", "73 deg", "2.4 um") with the fewest digits that read back,
// through the same parsing as the key it belongs to, to bitwise the same double. Reading a
// description therefore gives bitwise the same configuration. Rejected option: writing
// internal units only ("1.274 rad"), exact but unreadable next to the paper's tables.
//
// The one formatter of the input sections: the key tables (engine/config/key_table.hpp) and
// the custom writers (compression levels, populations) all go through it.
#pragma once

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "physics/unit_parse.hpp"

namespace claydem::engine {

// Shortest decimal text of `value` that reads back to the same double ("0.16", "1e-05").
std::string shortestText(double value);

struct UnitChoice {
  double value;           // stored units per 1 of this unit (stored: see QuantityFormat)
  std::string_view name;  // "nm"; empty for a bare number
};

// Which of a key's units is written. Both give exact text; they differ only in taste, and a
// key keeps the one its resolved.yaml has always used (the text is part of a run's
// fingerprint, engine/protocol/run_protocol.hpp, so it must not change under a resume).
enum class UnitPreference {
  // The first listed unit whose number needs at most 6 significant digits ("1e-19 J" rather
  // than "100 zJ"); beyond, the unit needing the fewest ("22.1 zJ" rather than
  // "2.2100000000000002e-20 J"). The `medium:` and `interaction:` sections.
  FirstListed,
  // The unit needing the fewest digits; on a tie the one whose number lies in [1, 1000)
  // ("2.4 um" rather than "2400 nm", "40 nm" rather than "0.04 um"), then the first listed.
  // The sections of `claydem run`.
  FewestDigits,
};

// How a key's text is read back: parseQuantity(text, dimension, bareUnitFactor), then
// `store` (nullptr: the value as parsed, in internal units). A key that keeps another unit
// converts here: concentration (mol/L to ions per nm^3), wall-clock times (internal ns to SI
// seconds).
struct QuantityFormat {
  physics::Dimension dimension = physics::Dimension::Dimensionless;
  std::span<const UnitChoice> units;  // written in one of these; empty: a bare shortest number
  UnitPreference preference = UnitPreference::FewestDigits;
  double bareUnitFactor = 0.0;               // as in physics::parseQuantity
  double (*store)(double parsed) = nullptr;  // parsed value -> stored value

  double stored(double parsed) const { return store ? store(parsed) : parsed; }
};

// The exact text of `stored` in the format's units, by its preference. Where none of them can
// hold the value exactly (a unit factor's rounding skips some doubles), any other unit of
// the dimension that can: a value given as "1.75 g/cm^3" is written back exactly even though
// 1750 kg/m^3 reads back one ulp off. Only if no unit at all is exact: 17 digits in the
// first unit.
std::string exactText(double stored, const QuantityFormat& format);

// The exact text of `stored` in one unit, nullopt if no text in that unit reads back.
std::optional<std::string> exactTextIn(double stored, UnitChoice unit,
                                       const QuantityFormat& format);

// Shorthands for the custom writers: a quantity in internal units, FewestDigits.
std::string quantityText(double internal, physics::Dimension dimension,
                         std::initializer_list<UnitChoice> units);
std::string lengthText(double nm);      // nm, um or pm
std::string pressureText(double mpa);   // MPa, kPa or Pa
std::string angleText(double radians);  // deg or rad, FirstListed (the interaction section's)

}  // namespace claydem::engine
