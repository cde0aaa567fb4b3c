#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frame/frame.h"
#include "render/antialias.h"
#include "render/gl_objects.h"
#include "render/glyph_atlas.h"
#include "render/osmesa_context.h"
#include "render/tessellate.h"

namespace spp::render {

// Draws frames with OpenGL on Mesa's software rasteriser, offscreen. Owns the
// context, the three programs (strokes, shapes, text), their buffers and the
// glyph atlas's texture. Every setup call is checked: a failure throws
// RenderError saying what failed.
class Renderer {
 public:
  Renderer(int width, int height, Antialias antialias,
           const std::string& fontPath = defaultFontPath());
  // Makes its context current, so that its GL objects are deleted there and
  // not in whichever context another renderer left current.
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the frame and returns its pixels: RGBA, bottom row first, valid
  // until the next draw.
  const std::vector<std::uint8_t>& draw(const frame::Frame& frame);

  int width() const { return context_.width(); }
  int height() const { return context_.height(); }
  std::string description() const { return context_.description(); }
  GlyphAtlas& atlas() { return atlas_; }

 private:
  struct Pipeline {
    Program program;
    VertexArray vertexArray;
    Buffer buffer;
  };
  void drawView(const frame::View& view);
  void flushStrokes();
  void flushShapes();
  void drawLabels(const std::vector<frame::Label>& labels);
  void checkError(const char* what) const;

  OsMesaContext context_;
  Pipeline stroke_, shape_, text_;
  Texture atlasTexture_;
  GlyphAtlas atlas_;
  std::optional<Framebuffer> msaaFramebuffer_;
  std::optional<Renderbuffer> msaaColor_;
  std::vector<StrokeVertex> strokes_;
  std::vector<ShapeVertex> shapes_;
};

}  // namespace spp::render
