#pragma once

#include <charconv>
#include <string>

namespace spp::output {

// A number in a CSV cell: the shortest text that reads back to the same
// double, so that tables are exact and deterministic. Writes at `at`, returns
// the end.
inline char* writeCsvNumber(char* at, char* end, double x) { return std::to_chars(at, end, x).ptr; }

inline std::string csvNumber(double x) {
  char buffer[32];
  return std::string(buffer, writeCsvNumber(buffer, buffer + sizeof buffer, x));
}

}  // namespace spp::output
