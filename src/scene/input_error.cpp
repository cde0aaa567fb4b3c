#include "scene/input_error.h"

namespace spp::scene {
namespace {

std::string formatError(const SourceLocation& where, const std::string& key,
                        const std::string& message) {
  std::string out = where.str() + ": error: ";
  if (!key.empty()) out += key + ": ";
  return out + message;
}

}  // namespace

SourceLocation SourceLocation::of(const toml::source_region& region,
                                  const std::string& fallbackOrigin) {
  SourceLocation loc;
  loc.origin = region.path ? *region.path : fallbackOrigin;
  if (loc.origin.starts_with(kOverrideOrigin)) return loc;  // one-line value: no position
  loc.line = static_cast<int>(region.begin.line);
  loc.column = static_cast<int>(region.begin.column);
  return loc;
}

std::string SourceLocation::str() const {
  if (line <= 0) return origin;
  return origin + ":" + std::to_string(line) + ":" + std::to_string(column);
}

InputError::InputError(SourceLocation where, std::string key, std::string message)
    : std::runtime_error(formatError(where, key, message)),
      where_(std::move(where)),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace spp::scene
