#pragma once

#include <stdexcept>

namespace spp::output {

// An output could not be written: a folder that is not there or not writable,
// a full disk (exit code 1).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace spp::output
