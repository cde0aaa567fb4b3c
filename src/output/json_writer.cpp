#include "output/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace spp::output {

std::string JsonObject::quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
          out += escape;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string JsonObject::number(double x, int significantDigits) {
  if (!std::isfinite(x)) return "null";
  char buffer[40];
  if (significantDigits > 0) {
    std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, x);
    return buffer;
  }
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

void JsonObject::key(std::string_view name) {
  if (multiline_) {
    text_ += text_.size() > 1 ? ",\n  " : "\n  ";
  } else if (text_.size() > 1) {
    text_ += ", ";
  }
  text_ += quoted(name) + ": ";
}

JsonObject& JsonObject::field(std::string_view k, std::string_view text) {
  key(k);
  text_ += quoted(text);
  return *this;
}

JsonObject& JsonObject::field(std::string_view k, const std::optional<std::string>& text) {
  key(k);
  text_ += text ? quoted(*text) : "null";
  return *this;
}

JsonObject& JsonObject::field(std::string_view k, double x) {
  key(k);
  text_ += number(x, digits_);
  return *this;
}

JsonObject& JsonObject::field(std::string_view k, const std::optional<double>& x) {
  key(k);
  text_ += x ? number(*x, digits_) : "null";
  return *this;
}

JsonObject& JsonObject::field(std::string_view k, long long integer) {
  key(k);
  text_ += std::to_string(integer);
  return *this;
}

JsonObject& JsonObject::field(std::string_view k, bool flag) {
  key(k);
  text_ += flag ? "true" : "false";
  return *this;
}

JsonObject& JsonObject::raw(std::string_view k, std::string_view json) {
  key(k);
  text_ += json;
  return *this;
}

}  // namespace spp::output
