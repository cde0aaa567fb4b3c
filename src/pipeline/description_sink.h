#pragma once

#include <cstdint>

#include "frame/frame.h"
#include "output/frame_sink.h"

namespace spp::pipeline {

// A frame sink that takes each frame's description before it is drawn: a
// vector still writes the description itself, not the pixels. It lives here,
// not in output/, because output/ writes pixels and never sees frame/.
class DescriptionSink : public output::FrameSink {
 public:
  // Valid only during the call.
  virtual void describe(std::int64_t index, const frame::Frame& frame) = 0;
};

}  // namespace spp::pipeline
