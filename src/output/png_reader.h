#pragma once

#include <string>

#include "output/image.h"

namespace spp::output {

// A PNG file decoded to 8-bit RGBA (any PNG colour type, with libpng's
// simplified API). Throws IoError naming the file when it cannot be read or
// is not a PNG.
Image readPng(const std::string& path);

}  // namespace spp::output
