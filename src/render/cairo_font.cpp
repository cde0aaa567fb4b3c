#include "render/cairo_font.h"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

namespace spp::render {
namespace {

// A FreeType library with its one face, released together.
struct FreetypeFace {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreetypeFace() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

const cairo_user_data_key_t kFaceKey{};

}  // namespace

CairoFont::CairoFont(const std::string& fontPath) {
  auto freetype = std::make_unique<FreetypeFace>();
  if (FT_Init_FreeType(&freetype->library) != 0) throw RenderError("FreeType could not start");
  if (FT_New_Face(freetype->library, fontPath.c_str(), 0, &freetype->face) != 0) {
    throw RenderError("cannot load the font " + fontPath);
  }
  // Outlines as the font draws them: the positions come from the atlas's
  // hinted layout, the shapes are the viewer's to render.
  face_.reset(cairo_ft_font_face_create_for_ft_face(freetype->face, FT_LOAD_NO_HINTING));
  checkCairo(cairo_font_face_status(face_.get()), "to make a font face of " + fontPath);
  const cairo_status_t attached =
      cairo_font_face_set_user_data(face_.get(), &kFaceKey, freetype.get(),
                                    [](void* p) { delete static_cast<FreetypeFace*>(p); });
  if (attached != CAIRO_STATUS_SUCCESS) face_.reset();  // before the face it draws with
  checkCairo(attached, "to attach the FreeType face");
  freetype.release();  // cairo's now
}

}  // namespace spp::render
