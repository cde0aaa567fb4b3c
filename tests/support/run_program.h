#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "support/temp_dir.h"

namespace spp::test {

struct ProgramResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

// Runs `spp ARGS` through the shell (ARGS already quoted as needed).
inline ProgramResult runSpp(const std::string& args) {
  TempDir capture;
  const auto out = capture.path() / "out", err = capture.path() / "err";
  const std::string command = std::string("'") + SPP_EXECUTABLE + "' " + args + " >'" +
                              out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  ProgramResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

}  // namespace spp::test
