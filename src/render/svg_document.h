#pragma once

#include <string>

#include "frame/frame.h"
#include "render/glyph_atlas.h"

namespace spp::render {

// The frame as an SVG document of the same size, drawn from the same
// description as the PNG: views as groups clipped to their viewports, lines as
// paths, ellipses, markers and arrow heads in the renderer's geometry, labels
// as text in the atlas's font, each run placed where the renderer sets it (so
// sub- and superscripts, kerning and ellipses agree with the PNG).
std::string svgDocument(const frame::Frame& frame, GlyphAtlas& atlas);

}  // namespace spp::render
