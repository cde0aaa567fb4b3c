#pragma once

#include <string>

#include "output/frame_sink.h"

namespace spp::output {

// One frame as one PNG file (`spp render --still T -o FILE.png`): the same
// bytes as that frame of a whole render. Written atomically at finish().
class StillImageWriter : public FrameSink {
 public:
  StillImageWriter(std::string path, int width, int height, int pngLevel);
  void write(std::int64_t index, const std::vector<std::uint8_t>& rgbaBottomUp) override;
  void finish() override;
  void discard() override {}

 private:
  std::string path_;
  int width_, height_, level_;
  std::vector<std::uint8_t> png_;
};

}  // namespace spp::output
