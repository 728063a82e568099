// Input diagnostics for YAML files (STYLE 7): every problem is collected with its 1-based
// line and column, then all are reported together.
//
// yaml-cpp pitfalls handled here once: operator[] on a non-const node inserts the key, on a
// scalar it throws, and a missing key yields an invalid node whose Mark() throws. Lookups
// therefore iterate the map (findKey) and positions go through markOf().
#include "engine/config/yaml_diagnostics.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace claydem::engine {
namespace {

std::string quoted(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  out += text;
  out += '"';
  return out;
}

const char* kindName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return "a single value";
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "nothing";
}

std::pair<int, int> markOf(const YAML::Node& node) {
  if (!node.IsDefined()) return {0, 0};
  try {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null() || mark.line < 0 || mark.column < 0) return {0, 0};
    return {mark.line + 1, mark.column + 1};
  } catch (const YAML::Exception&) {
    return {0, 0};
  }
}

std::string describeNode(const YAML::Node& node) {
  if (node.IsDefined() && node.IsScalar()) return quoted(node.Scalar());
  return kindName(node);
}

}  // namespace

std::string joinKeyNames(std::span<const std::string_view> names) {
  std::string out;
  for (const std::string_view name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string joinKeyPath(const std::string& path, std::string_view key) {
  if (path.empty()) return std::string(key);
  return path + "." + std::string(key);
}

YAML::Node findKey(const YAML::Node& map, std::string_view key) {
  if (!map.IsDefined() || !map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const auto& entry : map) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

void Diagnostics::add(const YAML::Node& where, std::string keyPath, std::string message,
                      std::string expected) {
  const auto [line, column] = markOf(where);
  addAtLine(line, column, std::move(keyPath), std::move(message), std::move(expected));
}

void Diagnostics::addAtLine(int line, int column, std::string keyPath, std::string message,
                            std::string expected) {
  items_.push_back(
      Diagnostic{line, column, std::move(keyPath), std::move(message), std::move(expected)});
}

std::string Diagnostics::format() const {
  std::string out;
  for (const Diagnostic& item : items_) {
    std::ostringstream line;
    line << file_;
    if (item.line > 0) line << ':' << item.line << ':' << item.column;
    line << ": ";
    if (!item.keyPath.empty()) line << item.keyPath << ": ";
    line << item.message;
    if (!item.expected.empty()) line << " (expected " << item.expected << ')';
    out += line.str() + "\n";
  }
  return out;
}

bool Diagnostics::checkKeys(const YAML::Node& map, const std::string& path,
                            std::span<const std::string_view> known) {
  if (!map.IsDefined() || map.IsNull()) return true;
  if (!map.IsMap()) {
    add(map, path, "must be a map of keys, got " + describeNode(map),
        "keys " + joinKeyNames(known));
    return false;
  }
  bool ok = true;
  std::vector<std::string> seen;
  for (const auto& entry : map) {
    const YAML::Node& keyNode = entry.first;
    if (!keyNode.IsScalar()) {
      add(keyNode, path, "a key must be a plain name, got " + describeNode(keyNode),
          "keys " + joinKeyNames(known));
      ok = false;
      continue;
    }
    const std::string& key = keyNode.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      const std::string nearest = nearestKey(key, known);
      if (!nearest.empty()) {
        add(keyNode, joinKeyPath(path, key),
            "unknown key '" + key + "' (did you mean '" + nearest + "'?)");
      } else {
        add(keyNode, joinKeyPath(path, key), "unknown key '" + key + "'",
            "one of " + joinKeyNames(known));
      }
      ok = false;
    } else if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      add(keyNode, joinKeyPath(path, key), "duplicate key '" + key + "'");
      ok = false;
    }
    seen.push_back(key);
  }
  return ok;
}

// A scalar value of `key`: the node, or an undefined node after reporting why not. Absent
// keys (and keys of a node that is not a map, which checkKeys reports) give an undefined
// node without a report.
YAML::Node Diagnostics::scalarValue(const YAML::Node& map, std::string_view key,
                                    const std::string& path, const std::string& expected) {
  const YAML::Node value = findKey(map, key);
  if (!value.IsDefined()) return value;
  if (!value.IsScalar()) {
    add(value, joinKeyPath(path, key), "must be a single value, got " + describeNode(value),
        expected);
    return YAML::Node(YAML::NodeType::Undefined);
  }
  return value;
}

void Diagnostics::missing(const YAML::Node& map, std::string_view key, const std::string& path,
                          std::string expected) {
  // Keys of a defined non-map node are not reported one by one: checkKeys reports the node.
  if (map.IsDefined() && !map.IsNull() && !map.IsMap()) return;
  add(map, joinKeyPath(path, key), "missing required key '" + std::string(key) + "'",
      std::move(expected));
}

void Diagnostics::rejectValue(const YAML::Node& map, std::string_view key, const std::string& path,
                              std::string_view requirement, std::string expected) {
  rejectNode(findKey(map, key), joinKeyPath(path, key), requirement, std::move(expected));
}

void Diagnostics::rejectNode(const YAML::Node& node, std::string keyPath,
                             std::string_view requirement, std::string expected) {
  add(node, std::move(keyPath), std::string(requirement) + ", got " + describeNode(node),
      std::move(expected));
}

std::optional<double> Diagnostics::quantityOf(const YAML::Node& node, const std::string& keyPath,
                                              physics::Dimension dimension, double bareUnitFactor) {
  const std::string expected = physics::describeExpected(dimension);
  if (!node.IsDefined() || !node.IsScalar()) {
    add(node, keyPath, "must be a single value, got " + describeNode(node), expected);
    return std::nullopt;
  }
  const Result<double> parsed = physics::parseQuantity(node.Scalar(), dimension, bareUnitFactor);
  if (!parsed) {
    add(node, keyPath, parsed.error());
    return std::nullopt;
  }
  return parsed.value();
}

std::optional<double> Diagnostics::quantity(const YAML::Node& map, std::string_view key,
                                            const std::string& path, physics::Dimension dimension,
                                            std::optional<double> fallback, double bareUnitFactor) {
  const std::string expected = physics::describeExpected(dimension);
  const YAML::Node present = findKey(map, key);
  if (!present.IsDefined()) {
    if (!fallback) missing(map, key, path, expected);
    return fallback;
  }
  const YAML::Node value = scalarValue(map, key, path, expected);
  if (!value.IsDefined()) return std::nullopt;
  return quantityOf(value, joinKeyPath(path, key), dimension, bareUnitFactor);
}

std::optional<double> Diagnostics::number(const YAML::Node& map, std::string_view key,
                                          const std::string& path, std::optional<double> fallback) {
  return quantity(map, key, path, physics::Dimension::Dimensionless, fallback);
}

std::optional<long long> Diagnostics::integer(const YAML::Node& map, std::string_view key,
                                              const std::string& path,
                                              std::optional<long long> fallback) {
  const std::string expected = "an integer, e.g. \"8\"";
  const YAML::Node present = findKey(map, key);
  if (!present.IsDefined()) {
    if (!fallback) missing(map, key, path, expected);
    return fallback;
  }
  const YAML::Node value = scalarValue(map, key, path, expected);
  if (!value.IsDefined()) return std::nullopt;
  const std::string& text = value.Scalar();
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  long long result = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), result);
  if (error != std::errc() || end != digits.data() + digits.size() || digits.empty() ||
      (digits.data() != text.data() && digits.front() == '-')) {
    add(value, joinKeyPath(path, key), "must be an integer, got " + quoted(text), expected);
    return std::nullopt;
  }
  return result;
}

std::optional<std::string> Diagnostics::choice(const YAML::Node& map, std::string_view key,
                                               const std::string& path,
                                               std::span<const std::string_view> allowed,
                                               std::optional<std::string> fallback) {
  const std::string expected = "one of " + joinKeyNames(allowed);
  const YAML::Node present = findKey(map, key);
  if (!present.IsDefined()) {
    if (!fallback) missing(map, key, path, expected);
    return fallback;
  }
  const YAML::Node value = scalarValue(map, key, path, expected);
  if (!value.IsDefined()) return std::nullopt;
  const std::string& text = value.Scalar();
  if (std::find(allowed.begin(), allowed.end(), text) != allowed.end()) return text;
  const std::string nearest = nearestKey(text, allowed);
  std::string message = "unknown value " + quoted(text);
  if (!nearest.empty()) message += " (did you mean " + quoted(nearest) + "?)";
  add(value, joinKeyPath(path, key), message, expected);
  return std::nullopt;
}

int editDistance(std::string_view a, std::string_view b) {
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string nearestKey(std::string_view key, std::span<const std::string_view> known) {
  const int limit = std::max(2, static_cast<int>(key.size()) / 2);
  std::string_view best;
  int bestDistance = limit + 1;
  for (std::string_view candidate : known) {
    const int distance = editDistance(key, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return std::string(best);
}

std::optional<YAML::Node> loadYamlFile(const std::string& path, Diagnostics& diagnostics) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    diagnostics.addAtLine(0, 0, "", "cannot open the file", "a readable YAML file");
  } catch (const YAML::ParserException& error) {
    const bool known = !error.mark.is_null() && error.mark.line >= 0;
    diagnostics.addAtLine(known ? error.mark.line + 1 : 0, known ? error.mark.column + 1 : 0, "",
                          "YAML syntax error: " + error.msg);
  } catch (const YAML::Exception& error) {
    diagnostics.addAtLine(0, 0, "", "cannot read YAML: " + error.msg);
  }
  return std::nullopt;
}

}  // namespace claydem::engine
