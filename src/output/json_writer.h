#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace spp::output {

// Builds one JSON object as text, fields in the order they are added, on one
// line: what `spp classify` and `spp basins` print and `run.json` holds.
// Strings are escaped; a missing or non-finite number is null.
class JsonObject {
 public:
  // How numbers are written: shortest round-trip (reads back to the same
  // double), or with a fixed number of significant digits.
  explicit JsonObject(int significantDigits = 0) : digits_(significantDigits) {}

  // One field a line, indented: for files people read (run.json).
  static JsonObject multiline() {
    JsonObject o;
    o.multiline_ = true;
    return o;
  }

  JsonObject& field(std::string_view key, std::string_view text);
  JsonObject& field(std::string_view key, const char* text) {
    return field(key, std::string_view(text));
  }
  JsonObject& field(std::string_view key, const std::string& text) {
    return field(key, std::string_view(text));
  }
  JsonObject& field(std::string_view key, const std::optional<std::string>& text);
  JsonObject& field(std::string_view key, double number);
  JsonObject& field(std::string_view key, const std::optional<double>& number);
  JsonObject& field(std::string_view key, long long integer);
  JsonObject& field(std::string_view key, int integer) {
    return field(key, static_cast<long long>(integer));
  }
  JsonObject& field(std::string_view key, bool flag);
  // A value that is already JSON text (a nested object or array).
  JsonObject& raw(std::string_view key, std::string_view json);

  std::string str() const { return text_ + (multiline_ && text_.size() > 1 ? "\n}" : "}"); }

  static std::string quoted(std::string_view text);
  static std::string number(double x, int significantDigits = 0);

 private:
  void key(std::string_view name);
  int digits_;
  bool multiline_ = false;
  std::string text_ = "{";
};

}  // namespace spp::output
