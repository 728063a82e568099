// docs/input-reference.md against the key tables (engine/config/key_table.hpp): every key of
// every table-driven section is documented, every documented key is read, and each
// documented default is the table's (for a value: the documented text reads, without error,
// to the member's initial value; for a custom key: the same words). The doc cannot drift
// from the code without failing here.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/config/scenario_config.hpp"

namespace claydem::engine {
namespace {

// One row of a documentation table: its keys (the backticked names of the first cell) and
// its default cell.
struct DocRow {
  std::vector<std::string> keys;
  std::string defaultCell;
};

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> backticked(const std::string& text) {
  std::vector<std::string> spans;
  const std::regex span("`([^`]*)`");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), span); it != std::sregex_iterator();
       ++it)
    spans.push_back((*it)[1]);
  return spans;
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(' ');
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(' ') - begin + 1);
}

// The cells of a table line; "\|" inside a cell is a literal bar.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  if (!out.empty() && out.front().empty()) out.erase(out.begin());
  return out;
}

// The tables under the heading "## `SECTION:`" or "### `SECTION:`", up to the next heading.
std::vector<std::vector<DocRow>> tablesUnder(const std::vector<std::string>& lines,
                                             const std::string& section) {
  std::vector<std::vector<DocRow>> tables;
  std::size_t i = 0;
  const std::regex heading("^#{2,3} `" + section + ":`$");
  while (i < lines.size() && !std::regex_match(lines[i], heading)) ++i;
  if (i == lines.size()) return tables;
  for (++i; i < lines.size() && (lines[i].empty() || lines[i][0] != '#'); ++i) {
    if (lines[i].rfind("|", 0) != 0) continue;
    std::vector<DocRow> table;
    for (i += 2; i < lines.size() && lines[i].rfind("|", 0) == 0; ++i) {  // after the header
      const std::vector<std::string> row = cells(lines[i]);
      if (row.size() < 3) continue;
      table.push_back({backticked(row[0]), row[2]});
    }
    tables.push_back(std::move(table));
    if (i >= lines.size() || (!lines[i].empty() && lines[i][0] == '#')) break;
  }
  return tables;
}

// The documented default: the first backticked span if the cell starts with one ("`10 nm`",
// "`{from: 1 kPa, ...}`: 17 levels"), else the words before any parenthesis ("unset",
// "the file's stem (`quickstart.yaml` -> ...)").
std::string documentedDefault(const std::string& cell) {
  if (!cell.empty() && cell[0] == '`') return backticked(cell).front();
  return trim(cell.substr(0, cell.find(" (")));
}

struct DocumentedSection {
  std::string section;  // as in scenarioSectionDocs()
  std::string heading;  // the doc's heading
  std::size_t table;    // which table under it
};

// platelets: the first table is the section's; the second lists a custom template's keys
// (readPrismNode), the third platelets.population's.
const DocumentedSection kDocumented[] = {
    {"scenario", "scenario", 0},
    {"platelets", "platelets", 0},
    {"platelets.population", "platelets", 2},
    {"box", "box", 0},
    {"medium", "medium", 0},
    {"interaction", "interaction", 0},
    {"integrator", "integrator", 0},
    {"rest", "rest", 0},
    {"sedimentation", "sedimentation", 0},
    {"compression", "compression", 0},
    {"output", "output", 0},
    {"checkpoint", "checkpoint", 0},
    {"guards", "guards", 0},
};

TEST(InputReference, EveryKeyOfEveryTableIsDocumentedWithItsDefault) {
  const std::vector<std::string> lines =
      readLines(std::string(CLAYDEM_SOURCE_DIR) + "/docs/input-reference.md");
  ASSERT_FALSE(lines.empty());
  const std::vector<SectionDoc> sections = scenarioSectionDocs();
  std::set<std::string> checked;
  for (const DocumentedSection& documented : kDocumented) {
    SCOPED_TRACE(documented.section);
    const SectionDoc* section = nullptr;
    for (const SectionDoc& candidate : sections)
      if (candidate.name == documented.section) section = &candidate;
    ASSERT_NE(section, nullptr);
    checked.insert(section->name);
    const std::vector<std::vector<DocRow>> tables = tablesUnder(lines, documented.heading);
    ASSERT_GT(tables.size(), documented.table);

    std::map<std::string, std::string> documentedDefaults;  // key -> default text
    for (const DocRow& row : tables[documented.table]) {
      for (std::string key : row.keys) {
        // scenario.name is written with its section.
        if (key.rfind(section->name + ".", 0) == 0) key = key.substr(section->name.size() + 1);
        // diameter's keys depend on its distribution: read by custom code
        // (population_config.cpp), not a table.
        if (section->name == "platelets.population" && key.rfind("diameter.", 0) == 0) continue;
        documentedDefaults[key] = documentedDefault(row.defaultCell);
      }
    }
    std::set<std::string> tableKeys;
    for (const KeyDoc& key : section->keys) {
      tableKeys.insert(key.name);
      const auto doc = documentedDefaults.find(key.name);
      if (doc == documentedDefaults.end()) {
        ADD_FAILURE() << key.name << " is not documented (default " << key.defaultText << ")";
        continue;
      }
      EXPECT_TRUE(key.isDefault(doc->second))
          << key.name << ": documented default \"" << doc->second << "\", the table's \""
          << key.defaultText << "\"";
    }
    for (const auto& [key, text] : documentedDefaults)
      EXPECT_TRUE(tableKeys.count(key)) << key << " is documented but no such key is read";
  }
  for (const SectionDoc& section : sections)
    EXPECT_TRUE(checked.count(section.name)) << section.name << " has no documentation check";
}

// The check itself: a wrong default or an unreadable one is caught, an equal one in another
// spelling is accepted.
TEST(InputReference, DefaultsAreComparedAsValues) {
  const std::vector<SectionDoc> sections = scenarioSectionDocs();
  const auto find = [&](const std::string& section, const std::string& name) -> const KeyDoc& {
    for (const SectionDoc& s : sections)
      if (s.name == section)
        for (const KeyDoc& key : s.keys)
          if (key.name == name) return key;
    throw std::runtime_error("no key " + section + "." + name);
  };
  const KeyDoc& gap = find("box", "min_initial_gap");
  EXPECT_EQ(gap.defaultText, "20 nm");
  EXPECT_TRUE(gap.isDefault("0.02 um"));
  EXPECT_FALSE(gap.isDefault("30 nm"));
  EXPECT_FALSE(gap.isDefault("twenty"));
  EXPECT_TRUE(find("rest", "mean_force_ratio").isDefault("1e-5"));
  EXPECT_TRUE(find("integrator", "time_step").isDefault("auto"));
  EXPECT_FALSE(find("integrator", "time_step").isDefault("5 us"));
  EXPECT_TRUE(find("interaction", "contact.modulus").isDefault("10 MPa"));
  EXPECT_TRUE(find("interaction", "contact.normal_stiffness").isDefault("unset"));
  EXPECT_TRUE(find("platelets.population", "seed").isDefault("box.seed"));
  EXPECT_FALSE(find("compression", "levels").isDefault("[1 kPa]"));
}

}  // namespace
}  // namespace claydem::engine
