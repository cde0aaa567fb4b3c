#pragma once

#include <string>

#include "render/cairo_handles.h"

namespace spp::render {

// The font file the glyph atlas rasterises, opened again for cairo (its own
// FreeType face: cairo sizes the face it is given, which would unsettle the
// atlas's). cairo may keep the face past this object in its caches; the
// FreeType face goes with cairo's last reference. Throws RenderError.
class CairoFont {
 public:
  explicit CairoFont(const std::string& fontPath);
  cairo_font_face_t* face() const { return face_.get(); }

 private:
  CairoFontFace face_;
};

}  // namespace spp::render
