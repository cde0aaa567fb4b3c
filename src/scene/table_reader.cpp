#include "scene/table_reader.h"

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

SourceLocation TableReader::locationOf(std::string_view key) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  return node ? sourceLocation(node->source(), tableLocation_.origin) : tableLocation_;
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(locationOf(key), dotted(key), message);
}

const toml::node* TableReader::find(std::string_view key) {
  if (table_ == nullptr) return nullptr;
  const toml::node* node = table_->get(key);
  if (node) read_.emplace(key);
  return node;
}

std::optional<double> TableReader::number(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_number()) fail(key, "expected a number, got " + describeType(*node));
  const double value = node->value<double>().value();
  if (!std::isfinite(value)) fail(key, "expected a finite number, got " + show(*node));
  return value;
}

double TableReader::requiredNumber(std::string_view key) {
  const std::optional<double> value = number(key);
  if (!value) throw InputError(tableLocation_, dotted(key), "required key is missing");
  return *value;
}

std::optional<std::int64_t> TableReader::integer(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return std::nullopt;
  if (!node->is_integer()) fail(key, "expected an integer, got " + describeType(*node));
  return node->value<std::int64_t>().value();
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
  const Eigen::Vector2d value((*array)[0].value<double>().value(),
                              (*array)[1].value<double>().value());
  if (!value.allFinite()) fail(key, "expected finite numbers, got " + show(*node));
  return value;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node* node = find(key);
  if (!node) return TableReader(nullptr, dotted(key), tableLocation_);
  if (!node->is_table()) fail(key, "expected a table, got " + describeType(*node));
  return TableReader(node->as_table(), dotted(key),
                     sourceLocation(node->source(), tableLocation_.origin));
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
    throw InputError(sourceLocation(where, tableLocation_.origin), dotted(first->str()),
                     "unknown key");
  }
}

}  // namespace spp::scene
