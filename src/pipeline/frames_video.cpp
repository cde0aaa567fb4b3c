#include "pipeline/frames_video.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "output/frame_sequence.h"
#include "output/io_error.h"
#include "output/png_reader.h"
#include "util/stop.h"

namespace spp::pipeline {

void encodeVideoFromFrames(const std::string& directory, std::int64_t frames,
                           const std::string& videoPath, output::VideoFormat format, int width,
                           int height, double fps, std::optional<int> crf) {
  output::VideoWriter video(videoPath, format, width, height, fps, crf);
  video.begin(frames);
  std::vector<std::uint8_t> bottomUp;
  for (std::int64_t k = 0; k < frames; ++k) {
    util::throwIfStopped();
    const std::string path =
        (std::filesystem::path(directory) / output::FrameSequenceWriter::frameName(k)).string();
    const output::Image image = output::readPng(path);
    if (image.width != width || image.height != height)
      throw output::IoError(path + " is " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + ", not the scene's " +
                            std::to_string(width) + "x" + std::to_string(height) +
                            ": render again with --force");
    // The sinks take the renderer's rows, bottom first.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    bottomUp.resize(row * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y)
      std::copy_n(image.rgba.begin() + static_cast<std::ptrdiff_t>(row * y), row,
                  bottomUp.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)));
    video.write(k, bottomUp);
  }
  video.finish();
}

}  // namespace spp::pipeline
