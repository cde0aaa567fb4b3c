#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "output/frame_sink.h"

namespace spp::output {

// An H.264 video made by the ffmpeg program from raw frames piped to it as
// they are drawn (no PNG round trip). Written to a temporary name and renamed
// by finish(); destroyed unfinished, it leaves nothing. Throws IoError, also
// when ffmpeg is not installed or fails.
class VideoWriter : public FrameSink {
 public:
  VideoWriter(std::string path, int width, int height, double fps);
  ~VideoWriter() override;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // RGBA, bottom row first (ffmpeg flips it); frames come in order.
  void write(std::int64_t index, const std::vector<std::uint8_t>& rgbaBottomUp) override;
  void finish() override;
  void discard() override;

 private:
  std::string path_;
  std::string temporary_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace spp::output
