#include "scene/toml_document.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spp::scene {

SourceLocation sourceLocation(const toml::source_region& region,
                              const std::string& fallbackOrigin) {
  SourceLocation loc;
  loc.origin = region.path ? *region.path : fallbackOrigin;
  // An override's or an option's one-line value: no position.
  if (loc.origin.starts_with("--")) return loc;
  loc.line = static_cast<int>(region.begin.line);
  loc.column = static_cast<int>(region.begin.column);
  return loc;
}

toml::table parseToml(std::string_view text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(sourceLocation(e.source(), path), "",
                     "TOML syntax: " + std::string(e.description()));
  }
}

toml::table readToml(const std::string& path, std::string_view what) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(SourceLocation{.origin = path}, "", "is a folder, not a " + std::string(what));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{.origin = path}, "",
                     "cannot read the " + std::string(what) + ": " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseToml(text.str(), path);
}

}  // namespace spp::scene
