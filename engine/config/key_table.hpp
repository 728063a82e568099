// One table per input section (issue 13): each key of a section is written once, as a row
// giving its name, the member it fills, its kind (a quantity of a physics::Dimension, an
// integer, a flag, a choice of words, or custom code), its range check with its message, its
// default (the member's initial value), the unit(s) it is written back in, and one line of
// help. The table drives
//   - the accepted-keys check (Diagnostics::checkKeys, with the nearest-key suggestion),
//   - the reading with validation (SectionReader, below: file:line:col errors, exit 2),
//   - the resolved description (resolved.yaml, exact: engine/config/exact_text.hpp),
//   - the documentation: docs/input-reference.md is checked against the tables by
//     tests/unit/engine/input_reference_test.cpp (every key documented, every documented key
//     read, the defaults agree).
// Special forms (compression.levels as a range or a list, platelets.templates as `paper` or
// a list, interaction.skip_vdw_between, ...) are Custom rows: the table still names the key
// (so the key check, the order of resolved.yaml and the documentation stay in one place) and
// calls the section's own code to read and describe it.
//
// Rows are read and described in table order: the order of resolved.yaml, which is part of
// a run's fingerprint and so never changes for an existing key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/config/exact_text.hpp"
#include "engine/config/yaml_diagnostics.hpp"

namespace claydem::engine {

// A validity check of a number with its message ("must be > 0, got \"-3 MPa\"").
struct Range {
  bool (*accepts)(double value);
  std::string_view requirement;  // "must be > 0"
};

namespace ranges {
inline constexpr Range kAny{[](double) { return true; }, ""};
inline constexpr Range kPositive{[](double x) { return x > 0; }, "must be > 0"};
inline constexpr Range kNonNegative{[](double x) { return x >= 0; }, "must be >= 0"};
inline constexpr Range kUnitInterval{[](double x) { return x >= 0 && x <= 1; },
                                     "must be in [0, 1]"};
inline constexpr Range kBelowOne{[](double x) { return x >= 0 && x < 1; }, "must be in [0, 1)"};
inline constexpr Range kUpToOne{[](double x) { return x > 0 && x <= 1; }, "must be in (0, 1]"};
inline constexpr Range kOpenUnit{[](double x) { return x > 0 && x < 1; }, "must be in (0, 1)"};
// An angle in [0, 90 deg] [rad], with a slack of 1e-12 rad: "90 deg" may round a little above
// pi/2.
inline constexpr Range kAcuteAngle{
    [](double x) { return x >= 0 && x <= 1.5707963267948966 + 1e-12; },
    "must be between 0 and 90 deg"};
}  // namespace ranges

// A word standing for a stored value: `auto` (0, an automatic rule), `none` (0, no limit),
// `never` (-1, never skip).
struct Keyword {
  std::string_view word;    // empty: no word
  double value = 0;         // the stored value it stands for (and is written back as)
  bool inExpected = false;  // the range message and the "expected" text name it:
                            // "must be > 0 or auto" (expected "a length, ..., or auto")
};

// How a quantity key is read and written.
struct QuantityRule {
  QuantityFormat format;
  Range range = ranges::kAny;
  Keyword keyword;
};

// How an integer key is read and written: low <= value <= high, or the keyword (0).
struct IntegerRule {
  long long low = 0;
  long long high = std::numeric_limits<long long>::max();
  Keyword keyword;
};

// Absent, empty or a map: a section whose keys can be read (checkKeys reports any other node).
bool isMapOrAbsent(const YAML::Node& node);
// A scalar equal to `word` ("auto", "none", "never").
bool isWord(const YAML::Node& node, std::string_view word);

// Reads the keys of one map with their range checks. Each leaves `io` unchanged (the
// default) when the key is absent or its value is rejected, so that later checks still run.
// The one reader of every input section (tables and custom code alike).
class SectionReader {
 public:
  SectionReader(const YAML::Node& map, std::string path, Diagnostics& diagnostics)
      : map_(map), path_(std::move(path)), diagnostics_(diagnostics) {}

  const std::string& path() const { return path_; }
  const YAML::Node& map() const { return map_; }
  YAML::Node find(std::string_view key) const { return findKey(map_, key); }
  Diagnostics& diagnostics() const { return diagnostics_; }

  // A quantity, or a bare number for Dimension::Dimensionless, stored as rule.format says.
  void quantity(std::string_view key, const QuantityRule& rule, double& io);
  // An integer; the error's example is the default (`io` before reading).
  void integer(std::string_view key, const IntegerRule& rule, long long& io);
  // true or false (also True, TRUE, False, FALSE).
  void flag(std::string_view key, bool& io);
  // One of `names`; `io` is an index into it.
  void choice(std::string_view key, std::span<const std::string_view> names, int& io);

 private:
  const YAML::Node& map_;
  std::string path_;
  Diagnostics& diagnostics_;
};

enum class KeyKind { Quantity, Integer, Flag, Choice, Custom, Section };

// One row of a section's table, for the configuration struct C it fills.
template <class C>
struct Key {
  using IntegerMember =
      std::variant<int C::*, long long C::*, unsigned long C::*, unsigned long long C::*>;

  std::string_view name;  // the YAML key
  KeyKind kind = KeyKind::Custom;
  std::string_view help;  // one line for the documentation

  double C::*number = nullptr;  // Quantity
  QuantityRule quantity;
  IntegerMember integerMember{};  // Integer
  IntegerRule integer;
  bool C::*flag = nullptr;  // Flag
  // Choice: the words in order, and the index of the member's value among them.
  std::vector<std::string_view> choices;
  std::function<int(const C&)> choiceOf;
  std::function<void(C&, int)> setChoice;
  // Custom: reads the key from its section map (nullptr: read elsewhere by the section's
  // code), and writes its value (an undefined node: not written).
  std::function<void(SectionReader&, C&)> read;
  std::function<YAML::Node(const C&)> describe;
  // Section: a nested map read into the same struct (interaction.contact).
  const std::vector<Key>* keys = nullptr;

  // Written to resolved.yaml only when this holds (nullptr: always).
  std::function<bool(const C&)> writtenIf;
  // The default as documented, when it is not a value the key reads ("unset", "required",
  // "the file's stem"); otherwise the documentation's default must read as the member's
  // initial value.
  std::string_view documentedDefault;

  Key&& writtenWhen(std::function<bool(const C&)> condition) && {
    writtenIf = std::move(condition);
    return std::move(*this);
  }
  Key&& documentedAs(std::string_view text) && {
    documentedDefault = text;
    return std::move(*this);
  }
};

template <class C>
using KeyTable = std::vector<Key<C>>;

// ---------------------------------------------------------------------------------------
// Rows.

template <class C>
Key<C> quantityKey(std::string_view name, double C::*member, QuantityFormat format, Range range,
                   std::string_view help, Keyword keyword = {}) {
  Key<C> key;
  key.name = name, key.kind = KeyKind::Quantity, key.help = help, key.number = member;
  key.quantity = QuantityRule{format, range, keyword};
  return key;
}

template <class C, class Int>
Key<C> integerKey(std::string_view name, Int C::*member, long long low, long long high,
                  std::string_view help, Keyword keyword = {}) {
  Key<C> key;
  key.name = name, key.kind = KeyKind::Integer, key.help = help, key.integerMember = member;
  key.integer = IntegerRule{low, high, keyword};
  return key;
}

template <class C>
Key<C> flagKey(std::string_view name, bool C::*member, std::string_view help) {
  Key<C> key;
  key.name = name, key.kind = KeyKind::Flag, key.help = help, key.flag = member;
  return key;
}

// The member's index among `values`, for a Choice row.
template <class C, class T, std::size_t N>
void bindChoice(Key<C>& key, T C::*member, const T (&values)[N]) {
  key.kind = KeyKind::Choice;
  key.choiceOf = [member, &values](const C& config) {
    for (std::size_t i = 0; i < N; ++i)
      if (values[i] == config.*member) return static_cast<int>(i);
    return 0;
  };
  key.setChoice = [member, &values](C& config, int index) { config.*member = values[index]; };
}

// A choice among `values` of the member, written as `names` (in the same order). `values`
// must have static storage.
template <class C, class T, std::size_t N>
Key<C> choiceKey(std::string_view name, T C::*member, const T (&values)[N],
                 const std::string_view (&names)[N], std::string_view help) {
  Key<C> key;
  key.name = name, key.help = help;
  key.choices.assign(names, names + N);
  bindChoice(key, member, values);
  return key;
}

// A choice among the values of an enumeration, written as their toString names.
template <class C, class Enum, std::size_t N>
Key<C> enumKey(std::string_view name, Enum C::*member, const Enum (&values)[N],
               std::string_view help) {
  Key<C> key;
  key.name = name, key.help = help;
  for (const Enum value : values) key.choices.emplace_back(toString(value));
  bindChoice(key, member, values);
  return key;
}

template <class C>
Key<C> customKey(std::string_view name, std::function<void(SectionReader&, C&)> read,
                 std::function<YAML::Node(const C&)> describe, std::string_view help) {
  Key<C> key;
  key.name = name, key.kind = KeyKind::Custom, key.help = help;
  key.read = std::move(read), key.describe = std::move(describe);
  return key;
}

template <class C>
Key<C> sectionKey(std::string_view name, const KeyTable<C>& keys, std::string_view help) {
  Key<C> key;
  key.name = name, key.kind = KeyKind::Section, key.help = help, key.keys = &keys;
  return key;
}

// ---------------------------------------------------------------------------------------
// What the tables drive.

template <class C>
std::vector<std::string_view> keyNames(const KeyTable<C>& table) {
  std::vector<std::string_view> names;
  for (const Key<C>& key : table) names.push_back(key.name);
  return names;
}

// checkKeys against the table's names; true if the node's keys can then be read.
template <class C>
bool checkSectionKeys(const KeyTable<C>& table, const YAML::Node& node, const std::string& path,
                      Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, path, keyNames(table));
  return isMapOrAbsent(node);
}

template <class C>
void readKeyValues(const KeyTable<C>& table, SectionReader& reader, C& config);

// Checks the keys of `node` and reads every row of the table into `config`.
template <class C>
void readSection(const KeyTable<C>& table, const YAML::Node& node, const std::string& path,
                 C& config, Diagnostics& diagnostics) {
  if (!checkSectionKeys(table, node, path, diagnostics)) return;
  SectionReader reader(node, path, diagnostics);
  readKeyValues(table, reader, config);
}

template <class C>
void readKeyValues(const KeyTable<C>& table, SectionReader& reader, C& config) {
  for (const Key<C>& key : table) {
    switch (key.kind) {
      case KeyKind::Quantity:
        reader.quantity(key.name, key.quantity, config.*key.number);
        break;
      case KeyKind::Integer:
        std::visit(
            [&](auto member) {
              long long value = static_cast<long long>(config.*member);
              reader.integer(key.name, key.integer, value);
              config.*member =
                  static_cast<std::remove_reference_t<decltype(config.*member)>>(value);
            },
            key.integerMember);
        break;
      case KeyKind::Flag:
        reader.flag(key.name, config.*key.flag);
        break;
      case KeyKind::Choice: {
        int index = key.choiceOf(config);
        reader.choice(key.name, key.choices, index);
        key.setChoice(config, index);
        break;
      }
      case KeyKind::Custom:
        if (key.read) key.read(reader, config);
        break;
      case KeyKind::Section:
        readSection(*key.keys, reader.find(key.name), joinKeyPath(reader.path(), key.name), config,
                    reader.diagnostics());
        break;
    }
  }
}

template <class C>
YAML::Node describeSection(const KeyTable<C>& table, const C& config);

// The value of one row as resolved.yaml writes it; undefined if not written.
template <class C>
YAML::Node describeKey(const Key<C>& key, const C& config) {
  if (key.writtenIf && !key.writtenIf(config)) return YAML::Node(YAML::NodeType::Undefined);
  switch (key.kind) {
    case KeyKind::Quantity: {
      const double value = config.*key.number;
      const Keyword& keyword = key.quantity.keyword;
      if (!keyword.word.empty() && value == keyword.value)
        return YAML::Node(std::string(keyword.word));
      return YAML::Node(exactText(value, key.quantity.format));
    }
    case KeyKind::Integer:
      return std::visit(
          [&](auto member) {
            const auto value = config.*member;
            const Keyword& keyword = key.integer.keyword;
            if (!keyword.word.empty() && static_cast<double>(value) == keyword.value)
              return YAML::Node(std::string(keyword.word));
            return YAML::Node(std::to_string(value));
          },
          key.integerMember);
    case KeyKind::Flag:
      return YAML::Node(config.*key.flag);
    case KeyKind::Choice:
      return YAML::Node(std::string(key.choices[static_cast<std::size_t>(key.choiceOf(config))]));
    case KeyKind::Custom:
      return key.describe ? key.describe(config) : YAML::Node(YAML::NodeType::Undefined);
    case KeyKind::Section:
      return describeSection(*key.keys, config);
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// Every row's value, in table order (the resolved section of resolved.yaml).
template <class C>
YAML::Node describeSection(const KeyTable<C>& table, const C& config) {
  YAML::Node node(YAML::NodeType::Map);
  for (const Key<C>& key : table) {
    YAML::Node value = describeKey(key, config);
    if (value.IsDefined()) node[std::string(key.name)] = value;
  }
  return node;
}

// ---------------------------------------------------------------------------------------
// Documentation.

// One documented key: its path within the section ("contact.modulus"), its help, its
// default as written back, and a check of a documented default against the table.
struct KeyDoc {
  std::string name;
  std::string help;
  std::string defaultText;  // the documented default, or the default as resolved.yaml writes it
  // True if `text` (a documented default) is this key's default: for a value, it reads without
  // error to the member's initial value; otherwise it is documentedDefault.
  std::function<bool(const std::string& text)> isDefault;
};

// One section of an input file with its documented keys.
struct SectionDoc {
  std::string name;  // "box", "interaction", "platelets.population"
  std::vector<KeyDoc> keys;
};

// A scalar's or a map's text for the documentation (YAML flow style).
std::string documentationText(const YAML::Node& node);

template <class C>
std::vector<KeyDoc> documentKeys(const KeyTable<C>& table, const C& defaults,
                                 const std::string& prefix = "") {
  std::vector<KeyDoc> docs;
  for (const Key<C>& key : table) {
    const std::string name = prefix + std::string(key.name);
    if (key.kind == KeyKind::Section) {
      std::vector<KeyDoc> nested = documentKeys(*key.keys, defaults, name + ".");
      docs.insert(docs.end(), nested.begin(), nested.end());
      continue;
    }
    KeyDoc doc;
    doc.name = name;
    doc.help = std::string(key.help);
    if (!key.documentedDefault.empty() || key.kind == KeyKind::Custom) {
      doc.defaultText = std::string(key.documentedDefault);
      doc.isDefault = [expected = doc.defaultText](const std::string& text) {
        return text == expected;
      };
    } else {
      doc.defaultText = documentationText(describeKey(key, defaults));
      doc.isDefault = [&key, defaults, expected = doc.defaultText](const std::string& text) {
        YAML::Node map(YAML::NodeType::Map);
        map[std::string(key.name)] = text;
        Diagnostics diagnostics("documentation");
        SectionReader reader(map, "", diagnostics);
        C read = defaults;
        readKeyValues(KeyTable<C>{key}, reader, read);
        return diagnostics.empty() && documentationText(describeKey(key, read)) == expected;
      };
    }
    docs.push_back(std::move(doc));
  }
  return docs;
}

}  // namespace claydem::engine
