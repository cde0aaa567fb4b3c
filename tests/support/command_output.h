#pragma once

#include <cstdio>
#include <string>

namespace spp::test {

// What a shell command prints on its standard output (the poppler and
// libxml2 tools that read a figure back); its exit status in `status`.
inline std::string commandOutput(const std::string& command, int* status = nullptr) {
  std::string out;
  if (std::FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    const int code = ::pclose(pipe);
    if (status) *status = code;
  } else if (status) {
    *status = -1;
  }
  return out;
}

}  // namespace spp::test
