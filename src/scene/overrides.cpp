#include "scene/overrides.h"

#include <cctype>
#include <string_view>
#include <vector>

#include "scene/input_error.h"
#include "scene/toml_document.h"

namespace spp::scene {
namespace {

SourceLocation overrideOrigin(const std::string& key) {
  return SourceLocation{.origin = std::string(kOverrideOrigin) + key};
}

std::string originOf(const Override& o) {
  return o.origin.empty() ? std::string(kOverrideOrigin) + o.key : o.origin;
}

std::vector<std::string> splitPath(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

bool isBareKey(std::string_view part) {
  if (part.empty()) return false;
  for (const char c : part) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}

}  // namespace

Override parseOverride(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(SourceLocation{.origin = "--set " + argument}, "",
                     "expected KEY=VALUE, for instance --set model.g=0.5");
  }
  Override o{argument.substr(0, eq), argument.substr(eq + 1)};
  if (o.value.find_first_of("\n\r") != std::string::npos) {
    throw InputError(overrideOrigin(o.key), o.key, "a value must be on one line");
  }
  for (const std::string& part : splitPath(o.key)) {
    if (!isBareKey(part)) {
      throw InputError(overrideOrigin(o.key), o.key,
                       "not a dotted key of letters, digits, '_' and '-'");
    }
  }
  return o;
}

void applyOverride(toml::table& document, const Override& o) {
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + o.value, originOf(o));
  } catch (const toml::parse_error& e) {
    throw InputError({.origin = originOf(o)}, o.key,
                     "'" + o.value + "' is not a TOML value (strings need quotes: '\"text\"')");
  }
  const std::vector<std::string> path = splitPath(o.key);
  toml::table* table = &document;
  std::string walked;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + path[i];
    toml::node* child = table->get(path[i]);
    if (child == nullptr) {
      table->insert(path[i], toml::table{});
      child = table->get(path[i]);
    }
    if (!child->is_table()) {
      throw InputError({.origin = originOf(o)}, o.key, walked + " is not a table");
    }
    table = child->as_table();
  }
  // Moved, not copied: a copied toml++ node drops its source region, which
  // carries the "--set KEY" origin.
  parsed.get("value")->visit(
      [&](auto&& node) { table->insert_or_assign(path.back(), std::move(node)); });
}

}  // namespace spp::scene
