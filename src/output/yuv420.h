#pragma once

#include <cstdint>
#include <vector>

namespace spp::output {

// The renderer's RGBA (bottom row first) as planar YUV 4:2:0 (yuv420p, top
// row first), BT.601 limited range as ffmpeg's own conversion makes it; odd
// sides are padded with white to the even ones yuv420p needs. Done here on
// the video's writer thread so that ffmpeg gets 1.5 bytes a pixel instead of
// 4 and spends its time encoding: at 1280x720 its conversion (with the flip
// and pad filters) took 4 ms a frame, this takes under 1.
void rgbaBottomUpToYuv420(const std::uint8_t* rgba, int width, int height,
                          std::vector<std::uint8_t>& yuv);

// The even sides of the planes.
inline int evenSide(int side) { return side + (side & 1); }

}  // namespace spp::output
