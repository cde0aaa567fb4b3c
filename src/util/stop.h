#pragma once

#include <exception>
#include <string>

// A run stopped by SIGINT or SIGTERM stops cleanly: the handler only records
// the signal; long loops (the integrators, the render loop, sweeps) ask for
// it and throw Stopped, and the unwinding that follows finishes or removes
// every file in flight. A second signal of the same kind ends the process
// at once, as the user expects of a second Ctrl-C.
namespace spp::util {

// Installs the handlers (once, at start-up).
void installStopHandlers();

// The signal that asked the run to stop, or 0.
int stopSignal();

// For a host that keeps its own signal handlers (the Python module, whose
// interpreter turns Ctrl-C into KeyboardInterrupt): ask the loops to stop as
// the handler would, and forget the request once the run has unwound.
void requestStop(int signal);
void clearStop();

class Stopped : public std::exception {
 public:
  explicit Stopped(int signal);
  // The same with what was left and how to continue.
  Stopped(int signal, const std::string& detail);
  int signal() const { return signal_; }
  const char* what() const noexcept override { return what_.c_str(); }

 private:
  int signal_;
  std::string what_;
};

// Throws Stopped when a signal asked the run to stop.
inline void throwIfStopped() {
  if (const int s = stopSignal()) throw Stopped(s);
}

// "SIGINT", "SIGTERM".
std::string signalName(int signal);

}  // namespace spp::util
