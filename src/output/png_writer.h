#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "output/image.h"

namespace spp::output {

// An 8-bit RGB PNG made by libpng from RGBA pixels stored bottom row first
// (as OSMesa leaves them; the rows are handed over reversed, the alpha byte
// skipped as filler), in memory. `level` is zlib's 0-9; no row filters, which
// on flat colours are 3-4x faster and no larger. Throws IoError.
std::vector<std::uint8_t> encodePng(const std::uint8_t* rgbaBottomUp, int width, int height,
                                    int level);

// The same written to a file, atomically (see AtomicFile). Throws IoError.
void writePng(const std::string& path, const std::uint8_t* rgbaBottomUp, int width, int height,
              int level);

// The same from an image (top row first).
void writePng(const std::string& path, const Image& image, int level);

// The libpng spp runs with ("1.6.39").
std::string pngVersion();

// Bytes to a file, atomically. Throws IoError.
void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace spp::output
