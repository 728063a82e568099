// The section reader of the key tables (see key_table.hpp).
#include "engine/config/key_table.hpp"

namespace claydem::engine {

bool isMapOrAbsent(const YAML::Node& node) {
  return !node.IsDefined() || node.IsNull() || node.IsMap();
}

bool isWord(const YAML::Node& node, std::string_view word) {
  return node.IsDefined() && node.IsScalar() && node.Scalar() == word;
}

void SectionReader::quantity(std::string_view key, const QuantityRule& rule, double& io) {
  const YAML::Node node = find(key);
  if (!node.IsDefined()) return;
  if (!rule.keyword.word.empty() && isWord(node, rule.keyword.word)) {
    io = rule.keyword.value;
    return;
  }
  const physics::Dimension dimension = rule.format.dimension;
  const std::optional<double> value =
      diagnostics_.quantity(map_, key, path_, dimension, std::nullopt, rule.format.bareUnitFactor);
  if (!value) return;
  if (!rule.range.accepts(*value)) {
    std::string requirement(rule.range.requirement);
    std::string expected = physics::describeExpected(dimension);
    if (rule.keyword.inExpected) {
      requirement += " or " + std::string(rule.keyword.word);
      expected += ", or " + std::string(rule.keyword.word);
    }
    diagnostics_.rejectValue(map_, key, path_, requirement, expected);
    return;
  }
  io = rule.format.stored(*value);
}

void SectionReader::integer(std::string_view key, const IntegerRule& rule, long long& io) {
  const YAML::Node node = find(key);
  if (!node.IsDefined()) return;
  if (!rule.keyword.word.empty() && isWord(node, rule.keyword.word)) {
    io = static_cast<long long>(rule.keyword.value);
    return;
  }
  const std::optional<long long> value = diagnostics_.integer(map_, key, path_, io);
  if (!value) return;
  if (*value < rule.low || *value > rule.high) {
    const std::string requirement =
        rule.high == std::numeric_limits<long long>::max()
            ? "must be >= " + std::to_string(rule.low)
            : "must be between " + std::to_string(rule.low) + " and " + std::to_string(rule.high);
    diagnostics_.rejectValue(map_, key, path_, requirement,
                             "an integer, e.g. \"" + std::to_string(io) + "\"");
    return;
  }
  io = *value;
}

void SectionReader::flag(std::string_view key, bool& io) {
  const YAML::Node node = find(key);
  if (!node.IsDefined()) return;
  static constexpr std::string_view kTrue[] = {"true", "True", "TRUE"};
  static constexpr std::string_view kFalse[] = {"false", "False", "FALSE"};
  if (node.IsScalar()) {
    for (const std::string_view word : kTrue) {
      if (node.Scalar() == word) {
        io = true;
        return;
      }
    }
    for (const std::string_view word : kFalse) {
      if (node.Scalar() == word) {
        io = false;
        return;
      }
    }
  }
  diagnostics_.rejectNode(node, joinKeyPath(path_, key), "must be true or false", "true or false");
}

void SectionReader::choice(std::string_view key, std::span<const std::string_view> names, int& io) {
  const std::optional<std::string> name = diagnostics_.choice(
      map_, key, path_, names, std::string(names[static_cast<std::size_t>(io)]));
  if (!name) return;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == *name) io = static_cast<int>(i);
  }
}

std::string documentationText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter emitter;
  emitter.SetMapFormat(YAML::Flow);
  emitter.SetSeqFormat(YAML::Flow);
  emitter << node;
  return emitter.c_str();
}

}  // namespace claydem::engine
