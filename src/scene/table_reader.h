#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "scene/edit_distance.h"
#include "scene/figure_length.h"
#include "scene/input_error.h"
#include "util/enum_names.h"

namespace spp::scene {

// Reads typed values from one TOML table (for the scene layer's .cpp files:
// it includes toml++) and remembers which keys it read, so
// that finish() can reject every key nobody asked for: a typo must not pass
// silently. Every error names the file position and the dotted key.
class TableReader {
 public:
  // table may be null (the section is absent): then every value is absent.
  TableReader(const toml::table* table, std::string prefix, SourceLocation tableLocation);

  std::optional<double> number(std::string_view key);  // finite; integers accepted
  double requiredNumber(std::string_view key);
  std::optional<std::int64_t> integer(std::string_view key);
  std::optional<bool> boolean(std::string_view key);
  std::optional<std::string> string(std::string_view key);
  std::optional<Eigen::Vector2d> pair(std::string_view key);  // [x, y], finite
  // A number or a non-empty array of them, all finite: one value or several.
  std::optional<std::vector<double>> numbers(std::string_view key);
  // A figure's side: an integer (pixels) or a string with a unit ("8.6cm").
  std::optional<FigureLength> figureLength(std::string_view key);
  // One of the names of an enum's table; anything else is an error that lists them.
  template <class E, std::size_t N>
  std::optional<E> enumeration(std::string_view key, const util::NameTable<E, N>& names) {
    const std::optional<std::string> name = string(key);
    if (!name) return std::nullopt;
    if (const std::optional<E> value = util::valueOf(names, *name)) return value;
    fail(key, "expected " + util::quotedNames(names) + ", got \"" + *name + "\"");
  }
  // An array of names, each one of an enum's table and none twice; an error
  // names the element (key[i]), what is accepted and the nearest name.
  template <class E, std::size_t N>
  std::optional<std::vector<E>> enumerationArray(std::string_view key,
                                                 const util::NameTable<E, N>& names) {
    std::vector<std::string_view> allowed;
    for (const util::Named<E>& n : names) allowed.push_back(n.name);
    const std::optional<std::vector<std::string>> read =
        nameArray(key, allowed, util::quotedNames(names));
    if (!read) return std::nullopt;
    std::vector<E> out;
    for (const std::string& name : *read) out.push_back(*util::valueOf(names, name));
    return out;
  }
  TableReader table(std::string_view key);  // a reader of nothing if absent
  // An array of tables (inline or [[key]]); each reader is named "key[i]".
  std::vector<TableReader> tableArray(std::string_view key);
  bool has(std::string_view key) const;
  bool isTable(std::string_view key) const;  // present and a table

  // Throws InputError for the first key (in file order) that was not read,
  // with the nearest key that was asked for ("did you mean").
  void finish() const;
  // Throws InputError for the first key (in file order) not among `keys`:
  // before anything is read, so that a misspelled section is named as such
  // rather than as the section's missing keys.
  void expectOnly(std::initializer_list<std::string_view> keys);
  // Records the location of every key this reader and its tables read.
  void recordLocations(std::shared_ptr<KeyLocations> into) { locations_ = std::move(into); }

  std::string dotted(std::string_view key) const;
  SourceLocation locationOf(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  const toml::node* find(std::string_view key);
  // enumerationArray's reading, with the names accepted and their listing.
  std::optional<std::vector<std::string>> nameArray(std::string_view key,
                                                    const std::vector<std::string_view>& allowed,
                                                    const std::string& listing);
  // A key of the table not asked for that is a likely misspelling of `key`.
  std::optional<std::string> misspelling(std::string_view key) const;
  // The asked-for key nearest to `unknown`, if any is near.
  std::optional<std::string> suggestionFor(std::string_view unknown) const;

  const toml::table* table_;
  std::string prefix_;
  SourceLocation tableLocation_;
  std::set<std::string, std::less<>> read_;
  std::set<std::string, std::less<>> asked_;  // read or not: for suggestions
  std::shared_ptr<KeyLocations> locations_;
};

// A short description of a TOML value's type for messages ("a string", ...).
std::string describeType(const toml::node& node);

}  // namespace spp::scene
