#include "scene/input_error.h"

namespace spp::scene {
namespace {

// Control characters (a newline in a quoted key or value) would break the
// one-line rule: they are shown escaped.
std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20)
      out += '?';
    else
      out += c;
  }
  return out;
}

std::string formatError(const SourceLocation& where, const std::string& key,
                        const std::string& message) {
  std::string out = where.str() + ": error: ";
  if (!key.empty()) out += key + ": ";
  return escaped(out + message);
}

}  // namespace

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
