// Input diagnostics for YAML files (STYLE 7). Every error is collected, then all are
// reported at once, each as
//   FILE:LINE:COL: key.path: message (expected ...)
// e.g.  scenarios/paper/n0.16.yaml:14:7: interaction.contact.modulus: must be > 0, got
//       "-3 MPa" (expected a pressure, e.g. "10 MPa")
// Lines and columns are 1-based (yaml-cpp's Mark is 0-based). Unknown keys are errors and
// name the nearest known key. Bad input makes the command exit with status 2 before
// anything is written.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "physics/unit_parse.hpp"

namespace claydem::engine {

struct Diagnostic {
  int line = 0;          // 1-based, 0 if unknown
  int column = 0;        // 1-based, 0 if unknown
  std::string keyPath;   // "interaction.contact.modulus"
  std::string message;   // "must be > 0, got \"-3 MPa\""
  std::string expected;  // "a pressure, e.g. \"10 MPa\"" (may be empty)
};

// Collects diagnostics for one file and reads typed values from yaml-cpp nodes.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }

  void add(const YAML::Node& where, std::string keyPath, std::string message,
           std::string expected = {});
  void addAtLine(int line, int column, std::string keyPath, std::string message,
                 std::string expected = {});
  // All diagnostics, one per line, in the order found.
  std::string format() const;

  // Reports every key of `map` that is not in `known`, naming the nearest known key
  // ("did you mean 'thickness'?"), and duplicate keys. Reports a node that is not a map;
  // an absent or empty node (an omitted section) is accepted. Returns true if all is well.
  bool checkKeys(const YAML::Node& map, const std::string& path,
                 std::span<const std::string_view> known);
  bool checkKeys(const YAML::Node& map, const std::string& path,
                 std::initializer_list<std::string_view> known) {
    return checkKeys(map, path, std::span(known.begin(), known.size()));
  }

  // Typed readers: return nullopt (after recording a diagnostic) when the value is
  // malformed; return `fallback` when the key is absent. Quantities are returned in
  // internal units; bareUnitFactor as in physics::parseQuantity.
  std::optional<double> quantity(const YAML::Node& map, std::string_view key,
                                 const std::string& path, physics::Dimension dimension,
                                 std::optional<double> fallback, double bareUnitFactor = 0.0);
  std::optional<double> number(const YAML::Node& map, std::string_view key, const std::string& path,
                               std::optional<double> fallback);
  std::optional<long long> integer(const YAML::Node& map, std::string_view key,
                                   const std::string& path, std::optional<long long> fallback);
  std::optional<std::string> choice(const YAML::Node& map, std::string_view key,
                                    const std::string& path,
                                    std::span<const std::string_view> allowed,
                                    std::optional<std::string> fallback);
  std::optional<std::string> choice(const YAML::Node& map, std::string_view key,
                                    const std::string& path,
                                    std::initializer_list<std::string_view> allowed,
                                    std::optional<std::string> fallback) {
    return choice(map, key, path, std::span(allowed.begin(), allowed.size()), std::move(fallback));
  }

  // Parses one node (a list element, a range bound) as a quantity; records a diagnostic
  // under `keyPath` and returns nullopt if it is not a valid scalar quantity.
  std::optional<double> quantityOf(const YAML::Node& node, const std::string& keyPath,
                                   physics::Dimension dimension, double bareUnitFactor = 0.0);
  // Records "missing required key 'KEY'" at the position of `map` (nothing if `map` is
  // defined but not a map: checkKeys reports that node).
  void missing(const YAML::Node& map, std::string_view key, const std::string& path,
               std::string expected = {});
  // Records "REQUIREMENT, got \"TEXT\"" at the value of `key` in `map`, e.g.
  // rejectValue(contact, "modulus", "interaction.contact", "must be > 0", ...) gives
  // interaction.contact.modulus: must be > 0, got "-3 MPa" (expected ...).
  void rejectValue(const YAML::Node& map, std::string_view key, const std::string& path,
                   std::string_view requirement, std::string expected = {});
  // The same for a node with its full key path.
  void rejectNode(const YAML::Node& node, std::string keyPath, std::string_view requirement,
                  std::string expected = {});

 private:
  YAML::Node scalarValue(const YAML::Node& map, std::string_view key, const std::string& path,
                         const std::string& expected);

  std::string file_;
  std::vector<Diagnostic> items_;
};

// The value of `key` in `map`, or an undefined node if the key is absent or `map` is not a
// map. Never inserts (unlike yaml-cpp's non-const operator[]) and never throws.
YAML::Node findKey(const YAML::Node& map, std::string_view key);
// "a, b, c": names of keys, sections or choices, for messages.
std::string joinKeyNames(std::span<const std::string_view> names);
// "path.key", or "key" at the top level (empty path).
std::string joinKeyPath(const std::string& path, std::string_view key);

// Levenshtein distance; used to suggest the nearest known key.
int editDistance(std::string_view a, std::string_view b);
// The element of `known` nearest to `key`, or empty if none is close (distance > max(2, |key|/2)).
std::string nearestKey(std::string_view key, std::span<const std::string_view> known);
inline std::string nearestKey(std::string_view key, std::initializer_list<std::string_view> known) {
  return nearestKey(key, std::span(known.begin(), known.size()));
}

// Loads a YAML file; on a syntax error records it (with line and column) and returns nullopt.
std::optional<YAML::Node> loadYamlFile(const std::string& path, Diagnostics& diagnostics);

}  // namespace claydem::engine
