#pragma once

#include <cstdio>
#include <string>

namespace spp::util {

// A line on stderr in spp's voice ("spp: ..."), for what the user should
// know while the run goes on.
inline void warn(const std::string& line) { std::fprintf(stderr, "spp: %s\n", line.c_str()); }

}  // namespace spp::util
