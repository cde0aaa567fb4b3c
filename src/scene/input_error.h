#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace spp::scene {

// Where a value came from: a file position, or a --set override.
struct SourceLocation {
  std::string origin;  // the file's path, or "--set KEY" for an override
  int line = 0;        // 0 when there is no position (an override, a missing file)
  int column = 0;

  std::string str() const;  // "file:line:col", "file" or "--set KEY"
};

// Where every key that was read stands, by its dotted name: for checks made
// after reading (a frame count from fps, speed and duration), which must name
// the file position too.
using KeyLocations = std::map<std::string, SourceLocation, std::less<>>;

// Invalid input (exit code 2): one line that says where, which key, and what.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string message);
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_;
  std::string message_;
};

// The source-path prefix given to --set values when they are parsed, so that
// the location of an overridden key names the override, not the file.
inline constexpr std::string_view kOverrideOrigin = "--set ";

}  // namespace spp::scene
