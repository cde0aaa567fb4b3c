#include "frame/text_format.h"

#include <cstdio>

namespace spp::frame {

namespace {

std::string withMinusSign(const char* buffer) {
  std::string out;
  for (const char* c = buffer; *c; ++c) {
    if (*c == '-') {
      out += "\u2212";
    } else {
      out += *c;
    }
  }
  return out;
}

}  // namespace

std::string formatNumber(double x, int significant) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, x);
  return withMinusSign(buffer);
}

std::string formatFixed(double x, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return withMinusSign(buffer);
}

}  // namespace spp::frame
