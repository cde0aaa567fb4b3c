#pragma once

#include <stdexcept>

namespace spp::render {

// The GL context, a shader, a framebuffer or a font could not be set up
// (exit code 1): the message says what failed.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace spp::render
