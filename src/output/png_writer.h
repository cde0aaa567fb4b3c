#pragma once

#include <cstdint>
#include <string>

#include "output/image.h"

namespace spp::output {

// Writes an 8-bit RGB PNG through libpng from RGBA pixels stored bottom row
// first (as OSMesa leaves them; the rows are handed over reversed, the alpha
// byte skipped as filler). `level` is zlib's 0-9; no row filters, which on flat
// colours are 3-4x faster and no larger. Atomic: see AtomicFile. Throws IoError.
void writePng(const std::string& path, const std::uint8_t* rgbaBottomUp, int width, int height,
              int level);

// The same from an image (top row first).
void writePng(const std::string& path, const Image& image, int level);

}  // namespace spp::output
