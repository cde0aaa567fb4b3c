#pragma once

#include <signal.h>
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

// Runs `spp ARGS` through the shell (ARGS already quoted as needed), after
// `prefix` (shell commands such as `ulimit -f 8;`).
inline ProgramResult runSpp(const std::string& args, const std::string& prefix = "") {
  TempDir capture;
  const auto out = capture.path() / "out", err = capture.path() / "err";
  const std::string command = prefix + " '" + SPP_EXECUTABLE + "' " + args + " >'" + out.string() +
                              "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str());
  ProgramResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

// spp started in the background, for tests that signal it.
class RunningSpp {
 public:
  explicit RunningSpp(const std::string& args) {
    const std::string command = std::string("exec '") + SPP_EXECUTABLE + "' " + args + " >'" +
                                (dir_.path() / "out").string() + "' 2>'" +
                                (dir_.path() / "err").string() + "' </dev/null";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~RunningSpp() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  void signal(int s) const { ::kill(pid_, s); }
  // The exit code, or 128 + the signal that ended it.
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string err() const { return readFile(dir_.path() / "err"); }

 private:
  TempDir dir_;
  pid_t pid_ = -1;
  bool waited_ = false;
};

}  // namespace spp::test
