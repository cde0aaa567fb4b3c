#include "output/still_image.h"

#include "output/io_error.h"
#include "output/png_writer.h"

namespace spp::output {

StillImageWriter::StillImageWriter(std::string path, int width, int height, int pngLevel)
    : path_(std::move(path)), width_(width), height_(height), level_(pngLevel) {}

void StillImageWriter::write(std::int64_t index, const std::vector<std::uint8_t>& pixels) {
  if (index == 0) png_ = encodePng(pixels.data(), width_, height_, level_);
}

void StillImageWriter::finish() {
  if (png_.empty()) throw IoError("no frame was drawn for " + path_);
  writeBytes(path_, png_);
}

}  // namespace spp::output
