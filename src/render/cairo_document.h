#pragma once

#include <string>

#include "render/cairo_handles.h"
#include "render/vector_format.h"

namespace spp::render {

// A one-page cairo document of a size in points, written into memory: the
// caller writes the bytes (atomically) where it wants them. finish() makes
// the bytes the same for the same drawing: no creation date in the PDF or
// the EPS, and the SVG's surface ids (a count over the process) renumbered
// from 1. Throws RenderError.
class CairoDocument {
 public:
  CairoDocument(VectorFormat format, double widthPt, double heightPt);
  CairoDocument(const CairoDocument&) = delete;
  CairoDocument& operator=(const CairoDocument&) = delete;

  cairo_surface_t* surface() const { return surface_.get(); }
  // Ends the document (nothing may be drawn after) and hands over its bytes.
  std::string finish();

 private:
  VectorFormat format_;
  std::string bytes_;
  CairoSurface surface_;
};

}  // namespace spp::render
