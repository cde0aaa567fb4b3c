#pragma once

#include <charconv>
#include <cstdio>
#include <sstream>
#include <string>

// Numbers in text, the three ways spp writes them.
namespace spp::util {

// As a message quotes a value the user gave: six significant digits, which
// is how a file writes most of them ("model.gamma = 2.5", not 2.500000 or
// 2.5000000000000004).
inline std::string numberText(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

// The shortest text that reads back as the same double ("0.1",
// "0.30000000000000004"): for files read again and figures' own labels.
inline std::string exactNumberText(double x) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

// Two significant digits, where a message gives a size rather than a value
// (a continuation's smallest step "0.0005", a multiplier "6e+05").
inline std::string roughNumberText(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", x);
  return text;
}

}  // namespace spp::util
