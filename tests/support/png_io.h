#pragma once

#include <png.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace spp::test {

// An RGBA image, top row first, read or written through libpng.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  const std::uint8_t* at(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

inline bool readPng(const std::string& path, Image& image) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&p, path.c_str())) return false;
  p.format = PNG_FORMAT_RGBA;
  image.width = static_cast<int>(p.width);
  image.height = static_cast<int>(p.height);
  image.rgba.resize(PNG_IMAGE_SIZE(p));
  return png_image_finish_read(&p, nullptr, image.rgba.data(), 0, nullptr) != 0;
}

inline bool writePng(const std::string& path, const Image& image) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  p.width = static_cast<png_uint_32>(image.width);
  p.height = static_cast<png_uint_32>(image.height);
  p.format = PNG_FORMAT_RGBA;
  return png_image_write_to_file(&p, path.c_str(), 0, image.rgba.data(), 0, nullptr) != 0;
}

// OSMesa's bottom-up RGBA as a top-down image.
inline Image fromBottomUp(const std::vector<std::uint8_t>& pixels, int width, int height) {
  Image image{width, height, std::vector<std::uint8_t>(pixels.size())};
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row), row,
                image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row));
  }
  return image;
}

}  // namespace spp::test
