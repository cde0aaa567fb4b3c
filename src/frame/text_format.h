#pragma once

#include <string>

namespace spp::frame {

// A number for a label: four significant digits, and a true minus sign (U+2212)
// rather than a hyphen.
std::string formatNumber(double x, int significant = 4);
// With a fixed number of decimals (a clock that does not jitter: "t = 520.00").
std::string formatFixed(double x, int decimals);

}  // namespace spp::frame
