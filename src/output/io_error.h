#pragma once

#include <stdexcept>

namespace spp::output {

// An output could not be written: a folder that is not there or not writable,
// a full disk (exit code 1).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output is being written by another running spp (exit code 1, with or
// without --force: it is not this run's to take).
class OutputBusy : public IoError {
 public:
  using IoError::IoError;
};

// Standard output was closed by its reader (`spp simulate | head`): not a
// failure of spp's; it stops quietly (exit 141, as a shell expects of SIGPIPE).
class BrokenPipe : public std::runtime_error {
 public:
  BrokenPipe() : std::runtime_error("standard output closed") {}
};

// An output folder or file holds something this run must not overwrite or
// cannot continue (exit code 2): another scene's run, an interrupted run
// without --resume or --force.
class OutputConflict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace spp::output
