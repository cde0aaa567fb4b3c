#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace spp::output {

// An RGBA image, top row first, 8 bits a channel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  const std::uint8_t* at(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 4];
  }
  std::uint8_t* at(int x, int y) {
    return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 4];
  }
};

// The renderer's pixels (RGBA, bottom row first) as an image.
Image fromBottomUp(const std::vector<std::uint8_t>& pixels, int width, int height);

}  // namespace spp::output
