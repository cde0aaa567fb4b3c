#include "scene/table_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "scene/toml_document.h"

namespace spp::scene {
namespace {

std::string show(const toml::node& node) {
  std::ostringstream out;
  node.visit([&](auto&& n) { out << n; });
  return out.str();
}

// A TOML number as a double. toml++'s own conversion refuses integers that
// a double cannot hold exactly (beyond 2^53); a scene's number is a double,
// so such an integer is taken as the nearest one.
double numberOf(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  return node.as_floating_point()->get();
}

}  // namespace

std::string describeType(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date or time";
    default:
      return "a value";
  }
}

TableReader::TableReader(const toml::table* table, std::string prefix, SourceLocation tableLocation)
    : table_(table), prefix_(std::move(prefix)), tableLocation_(std::move(tableLocation)) {}

std::string TableReader::dotted(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

bool TableReader::has(std::string_view key) const {
  return table_ != nullptr && table_->get(key) != nullptr;
}

bool TableReader::isTable(std::string_view key) const {
  return table_ != nullptr && table_->get(key) != nullptr && table_->get(key)->is_table();
}

SourceLocation TableReader::locationOf(std::string_view key) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  return node ? sourceLocation(node->source(), tableLocation_.origin) : tableLocation_;
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(locationOf(key), dotted(key), message);
}

const toml::node* TableReader::find(std::string_view key) {
  asked_.emplace(key);
  if (table_ == nullptr) return nullptr;
  const toml::node* node = table_->get(key);
  if (node) {
    read_.emplace(key);
    if (locations_) (*locations_)[dotted(key)] = locationOf(key);
  }
  return node;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment: insertions, deletions, substitutions and
  // swaps of neighbours ("widht") each count one.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

namespace {
// Near enough to be a typo: one edit in a short key, two in a longer one.
bool near(std::string_view a, std::string_view b) {
  return editDistance(a, b) <= (std::max(a.size(), b.size()) > 5 ? 2u : 1u);
}
}  // namespace

std::optional<std::string> TableReader::suggestionFor(std::string_view unknown) const {
  std::optional<std::string> best;
  std::size_t bestDistance = 0;
  for (const std::string& known : asked_) {
    if (!near(unknown, known)) continue;
    const std::size_t d = editDistance(unknown, known);
    if (!best || d < bestDistance) best = known, bestDistance = d;
  }
  return best;
}

std::optional<std::string> TableReader::misspelling(std::string_view key) const {
  if (table_ == nullptr) return std::nullopt;
  for (auto&& [k, node] : *table_) {
    if (!read_.count(k.str()) && !asked_.count(k.str()) && near(k.str(), key))
      return std::string(k.str());
  }
  return std::nullopt;
}

std::optional<double> TableReader::number(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_number()) fail(key, "expected a number, got " + describeType(*node));
  const double value = numberOf(*node);
  if (!std::isfinite(value)) fail(key, "expected a finite number, got " + show(*node));
  return value;
}

double TableReader::requiredNumber(std::string_view key) {
  const std::optional<double> value = number(key);
  if (!value) {
    // "kapa = 0.2" is a misspelled kappa, not a missing one: name it.
    if (const auto typo = misspelling(key)) {
      // At the key itself, as finish() names unknown keys.
      SourceLocation at = locationOf(*typo);
      for (auto&& [k, node] : *table_) {
        if (k.str() == *typo && k.source().path) at = sourceLocation(k.source(), at.origin);
      }
      throw InputError(at, dotted(*typo),
                       "unknown key; did you mean \"" + std::string(key) + "\"?");
    }
    throw InputError(tableLocation_, dotted(key), "required key is missing");
  }
  return *value;
}

std::optional<std::int64_t> TableReader::integer(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_integer()) fail(key, "expected an integer, got " + describeType(*node));
  return node->value<std::int64_t>().value();
}

std::optional<FigureLength> TableReader::figureLength(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  std::string text;
  if (node->is_integer()) {
    text = std::to_string(node->value<std::int64_t>().value());
  } else if (node->is_string()) {
    text = node->value<std::string>().value();
  } else {
    fail(key, "expected pixels (1600) or a length with its unit (\"8.6cm\"), got " +
                  describeType(*node));
  }
  std::string why;
  const std::optional<FigureLength> length = parseFigureLength(text, why);
  if (!length) fail(key, why);
  return length;
}

std::optional<bool> TableReader::boolean(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_boolean()) fail(key, "expected true or false, got " + describeType(*node));
  return node->value<bool>().value();
}

std::optional<std::string> TableReader::string(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_string()) fail(key, "expected a string, got " + describeType(*node));
  return node->value<std::string>().value();
}

std::optional<Eigen::Vector2d> TableReader::pair(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array || array->size() != 2 || !(*array)[0].is_number() || !(*array)[1].is_number()) {
    fail(key, "expected an array of two numbers, [x, y], got " +
                  (array ? show(*node) : describeType(*node)));
  }
  const Eigen::Vector2d value(numberOf((*array)[0]), numberOf((*array)[1]));
  if (!value.allFinite()) fail(key, "expected finite numbers, got " + show(*node));
  return value;
}

std::optional<std::vector<double>> TableReader::numbers(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (node->is_number()) return std::vector<double>{*number(key)};
  const toml::array* array = node->as_array();
  if (!array || array->empty() ||
      !std::all_of(array->begin(), array->end(), [](const toml::node& n) { return n.is_number(); }))
    fail(key, "expected a number or a non-empty array of numbers, got " +
                  (array ? show(*node) : describeType(*node)));
  std::vector<double> out;
  for (const toml::node& element : *array) out.push_back(numberOf(element));
  if (!std::all_of(out.begin(), out.end(), [](double v) { return std::isfinite(v); }))
    fail(key, "expected finite numbers, got " + show(*node));
  return out;
}

std::optional<std::vector<std::string>> TableReader::nameArray(
    std::string_view key, const std::vector<std::string_view>& allowed,
    const std::string& listing) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) fail(key, "expected an array of names (" + listing + "), got " + describeType(*node));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = (*array)[i];
    const std::string name = dotted(key) + "[" + std::to_string(i) + "]";
    const SourceLocation at = sourceLocation(element.source(), tableLocation_.origin);
    if (!element.is_string())
      throw InputError(at, name, "expected a string, got " + describeType(element));
    const std::string value = element.value<std::string>().value();
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      std::string hint;
      for (const std::string_view a : allowed) {
        if (near(a, value)) hint = "; did you mean \"" + std::string(a) + "\"?";
      }
      throw InputError(at, name, "expected " + listing + ", got \"" + value + "\"" + hint);
    }
    if (std::find(out.begin(), out.end(), value) != out.end())
      throw InputError(at, name, "\"" + value + "\" is listed twice");
    out.push_back(value);
  }
  return out;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node* node = find(key);
  TableReader child = !node ? TableReader(nullptr, dotted(key), tableLocation_)
                            : TableReader(node->as_table(), dotted(key),
                                          sourceLocation(node->source(), tableLocation_.origin));
  if (node && !node->is_table()) fail(key, "expected a table, got " + describeType(*node));
  child.locations_ = locations_;
  return child;
}

std::vector<TableReader> TableReader::tableArray(std::string_view key) {
  std::vector<TableReader> out;
  const toml::node* node = find(key);
  if (!node) return out;
  const toml::array* array = node->as_array();
  if (!array) fail(key, "expected an array of tables, got " + describeType(*node));
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = (*array)[i];
    const std::string name = dotted(key) + "[" + std::to_string(i) + "]";
    if (!element.is_table()) {
      throw InputError(sourceLocation(element.source(), tableLocation_.origin), name,
                       "expected a table, got " + describeType(element));
    }
    out.emplace_back(element.as_table(), name,
                     sourceLocation(element.source(), tableLocation_.origin));
    out.back().locations_ = locations_;
  }
  return out;
}

void TableReader::finish() const {
  if (table_ == nullptr) return;
  // Report the earliest unknown key in the file, whatever the map order.
  const toml::key* first = nullptr;
  const toml::node* firstNode = nullptr;
  for (auto&& [key, node] : *table_) {
    if (read_.count(key.str())) continue;
    const auto& at = key.source().begin;
    const auto& best = first ? first->source().begin : at;
    if (!first || at.line < best.line || (at.line == best.line && at.column < best.column)) {
      first = &key;
      firstNode = &node;
    }
  }
  if (first) {
    // A key that a --set inserted has no position of its own; its value has.
    const toml::source_region& where = first->source().path ? first->source() : firstNode->source();
    const std::optional<std::string> suggestion = suggestionFor(first->str());
    // A table at the top of a file is a section: say so, in its own syntax.
    const bool section = prefix_.empty() && firstNode->is_table();
    const std::string what = section ? "unknown section" : "unknown key";
    const std::string hint = !suggestion ? ""
                             : section   ? "; did you mean [" + *suggestion + "]?"
                                         : "; did you mean \"" + *suggestion + "\"?";
    throw InputError(sourceLocation(where, tableLocation_.origin), dotted(first->str()),
                     what + hint);
  }
}

void TableReader::expectOnly(std::initializer_list<std::string_view> keys) {
  for (const std::string_view k : keys) asked_.emplace(k);
  if (table_ == nullptr) return;
  TableReader probe = *this;
  for (const std::string_view k : keys) probe.read_.emplace(k);
  probe.finish();
}

}  // namespace spp::scene
