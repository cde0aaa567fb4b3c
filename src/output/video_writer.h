#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace spp::output {

// An H.264 video made by the ffmpeg program from raw frames piped to it as
// they are drawn (no PNG round trip). Written to a temporary name and renamed
// by finish(); destroyed unfinished, it leaves nothing. Throws IoError, also
// when ffmpeg is not installed or fails.
class VideoWriter {
 public:
  VideoWriter(std::string path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // RGBA, bottom row first (ffmpeg flips it).
  void write(const std::vector<std::uint8_t>& pixels);
  void finish();

 private:
  std::string path_;
  std::string temporary_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace spp::output
