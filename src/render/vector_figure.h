#pragma once

#include <string>

#include "frame/frame.h"
#include "render/glyph_atlas.h"
#include "render/vector_format.h"

namespace spp::render {

struct VectorPage {
  VectorFormat format = VectorFormat::kPdf;
  // The frame's pixels per point of the page (1/72 inch): at 1 a 640x400
  // frame is a 640x400 pt page; a physical size (8.6 cm wide) is a factor.
  double pixelsPerPoint = 1.0;
};

// The frame as a PDF, SVG or EPS document (its bytes), drawn with cairo from
// the same description as the renderer's PNG and in its geometry: views
// clipped to their viewports, lines as one path each (one per step of a
// fade), dashes as a dash pattern, markers, arrows and ellipses as the
// renderer shapes them, and labels in the atlas's font where the atlas sets
// them. PDF and EPS embed the font's glyphs and keep text as text; SVG draws
// the glyphs as outlines. No bitmaps; EPS (PostScript has no transparency)
// has translucent colours laid over the background. The same frame gives the
// same bytes. Throws RenderError.
std::string vectorFigure(const frame::Frame& frame, const VectorPage& page, GlyphAtlas& atlas);

}  // namespace spp::render
