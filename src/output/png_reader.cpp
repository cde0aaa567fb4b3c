#include "output/png_reader.h"

#include <png.h>

#include <algorithm>

#include "output/io_error.h"

namespace spp::output {

Image fromBottomUp(const std::vector<std::uint8_t>& pixels, int width, int height) {
  Image image{.width = width, .height = height, .rgba = std::vector<std::uint8_t>(pixels.size())};
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row), row,
                image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row));
  }
  return image;
}

Image readPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw IoError("cannot read " + path + " as a PNG: " + png.message);
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw IoError("cannot decode " + path + ": " + why);
  }
  return image;
}

}  // namespace spp::output
