#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "output/video_writer.h"

namespace spp::pipeline {

// The video of a folder's frames 0 .. frames - 1, read back from their PNGs
// (lossless: the pixels the renderer gave), for a render that finds its run
// drawn already. Throws IoError where a frame is missing, unreadable or not
// width x height.
void encodeVideoFromFrames(const std::string& directory, std::int64_t frames,
                           const std::string& videoPath, output::VideoFormat format, int width,
                           int height, double fps, std::optional<int> crf);

}  // namespace spp::pipeline
