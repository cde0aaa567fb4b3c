#pragma once

#include <cairo.h>

#include <memory>
#include <string>

#include "render/render_error.h"

// cairo's reference-counted objects owned by value: move-only, released once
// by their destructor. cairo is named in render/ only.
namespace spp::render {

struct CairoRelease {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  void operator()(cairo_font_face_t* f) const { cairo_font_face_destroy(f); }
  void operator()(cairo_font_options_t* o) const { cairo_font_options_destroy(o); }
};
using CairoContext = std::unique_ptr<cairo_t, CairoRelease>;
using CairoSurface = std::unique_ptr<cairo_surface_t, CairoRelease>;
using CairoFontFace = std::unique_ptr<cairo_font_face_t, CairoRelease>;
using CairoFontOptions = std::unique_ptr<cairo_font_options_t, CairoRelease>;

// cairo keeps its first error in the object and ignores what follows: one
// check after each step says which step failed.
inline void checkCairo(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw RenderError("cairo failed " + what + ": " + cairo_status_to_string(status));
  }
}

}  // namespace spp::render
