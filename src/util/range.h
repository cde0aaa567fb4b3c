#pragma once

namespace spp::util {

// A closed or half-open interval of accepted values, with the reasons a
// message gives for its ends.
struct Range {
  double lo;
  double hi;
  bool loOpen;                  // lo itself refused (> lo), or accepted (>= lo)
  const char* why;              // said when a value is beyond hi
  const char* loWhy = nullptr;  // said when a value is below lo, where it has a reason

  constexpr bool contains(double x) const { return (loOpen ? x > lo : x >= lo) && x <= hi; }
};

}  // namespace spp::util
