#include "render/renderer.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <variant>

#include "render/render_error.h"
#include "render/shader_program.h"

namespace spp::render {
namespace {

// An overload set for std::visit.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// Clang 14 does not deduce an aggregate's template arguments by itself.
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

struct TextVertex {
  float x, y, u, v, r, g, b, a;
};

void attribute(GLuint index, int components, std::size_t stride, std::size_t offset) {
  gl::EnableVertexAttribArray(index);
  gl::VertexAttribPointer(index, components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride),
                          reinterpret_cast<const void*>(offset));
}

void setViewportUniforms(const Program& program, int width, int height, float feather) {
  gl::UseProgram(program.id());
  gl::Uniform2f(gl::GetUniformLocation(program.id(), "u_viewport"), static_cast<float>(width),
                static_cast<float>(height));
  const GLint featherAt = gl::GetUniformLocation(program.id(), "u_feather");
  if (featherAt >= 0) gl::Uniform1f(featherAt, feather);
}

template <class Vertex>
void upload(const Buffer& buffer, const std::vector<Vertex>& vertices) {
  gl::BindBuffer(GL_ARRAY_BUFFER, buffer.id());
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STREAM_DRAW);
}

}  // namespace

Renderer::Renderer(int width, int height, Antialias antialias, const std::string& fontPath)
    : context_(width, height),
      stroke_{buildProgram("stroke.vert", "stroke.frag"), {}, {}},
      shape_{buildProgram("shape.vert", "shape.frag"), {}, {}},
      text_{buildProgram("text.vert", "text.frag"), {}, {}},
      // Text grows with the image: so does the atlas (the texture's limit caps it).
      atlas_(fontPath,
             std::clamp(
                 static_cast<int>(std::bit_ceil(static_cast<unsigned>(std::max(width, height)))),
                 1024, 8192)) {
  // Vertex layouts (the shaders' locations).
  gl::BindVertexArray(stroke_.vertexArray.id());
  gl::BindBuffer(GL_ARRAY_BUFFER, stroke_.buffer.id());
  attribute(0, 2, sizeof(StrokeVertex), offsetof(StrokeVertex, x));
  attribute(1, 1, sizeof(StrokeVertex), offsetof(StrokeVertex, across));
  attribute(2, 1, sizeof(StrokeVertex), offsetof(StrokeVertex, halfWidth));
  attribute(3, 4, sizeof(StrokeVertex), offsetof(StrokeVertex, r));
  gl::BindVertexArray(shape_.vertexArray.id());
  gl::BindBuffer(GL_ARRAY_BUFFER, shape_.buffer.id());
  attribute(0, 2, sizeof(ShapeVertex), offsetof(ShapeVertex, x));
  attribute(1, 2, sizeof(ShapeVertex), offsetof(ShapeVertex, localX));
  attribute(2, 4, sizeof(ShapeVertex), offsetof(ShapeVertex, sizeX));
  attribute(3, 4, sizeof(ShapeVertex), offsetof(ShapeVertex, fill));
  attribute(4, 4, sizeof(ShapeVertex), offsetof(ShapeVertex, stroke));
  gl::BindVertexArray(text_.vertexArray.id());
  gl::BindBuffer(GL_ARRAY_BUFFER, text_.buffer.id());
  attribute(0, 2, sizeof(TextVertex), offsetof(TextVertex, x));
  attribute(1, 2, sizeof(TextVertex), offsetof(TextVertex, u));
  attribute(2, 4, sizeof(TextVertex), offsetof(TextVertex, r));
  checkError("setting up the vertex arrays");

  // Analytic coverage feathers over one pixel; MSAA and "none" draw hard edges.
  const float feather = antialias == Antialias::kAnalytic ? 1.0f : 0.0f;
  setViewportUniforms(stroke_.program, width, height, feather);
  setViewportUniforms(shape_.program, width, height, feather);
  setViewportUniforms(text_.program, width, height, 0.0f);
  gl::Uniform1i(gl::GetUniformLocation(text_.program.id(), "u_atlas"), 0);

  gl::BindTexture(GL_TEXTURE_2D, atlasTexture_.id());
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl::TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_.side(), atlas_.side(), 0, GL_RED, GL_UNSIGNED_BYTE,
                 nullptr);
  checkError("creating the glyph atlas texture");

  if (antialias == Antialias::kMsaa4) {
    msaaFramebuffer_.emplace();
    msaaColor_.emplace();
    gl::BindRenderbuffer(GL_RENDERBUFFER, msaaColor_->id());
    gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
    gl::BindFramebuffer(GL_FRAMEBUFFER, msaaFramebuffer_->id());
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                msaaColor_->id());
    if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("the 4x multisampled framebuffer is incomplete");
    }
    gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
    // Shapes and strokes take their edges from distances in the fragment
    // shader, not from triangle edges: MSAA smooths them only when every
    // sample is shaded (GL 4.0).
    gl::Enable(GL_SAMPLE_SHADING);
    gl::MinSampleShading(1.0f);
    checkError("creating the multisampled framebuffer");
  }

  gl::Enable(GL_BLEND);
  // Separate alpha: plain SRC_ALPHA blending leaves destination alpha below 1
  // and the PNG comes out translucent.
  gl::BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl::Viewport(0, 0, width, height);
  checkError("setting the blend state");
}

Renderer::~Renderer() {
  try {
    context_.makeCurrent();
  } catch (const RenderError&) {
    // Nothing to delete into: the members' names go with the context.
  }
}

void Renderer::checkError(const char* what) const {
  const GLenum error = gl::GetError();
  if (error != GL_NO_ERROR) {
    throw RenderError(std::string("OpenGL error ") + std::to_string(error) + " while " + what);
  }
}

void Renderer::flushStrokes() {
  if (strokes_.empty()) return;
  gl::UseProgram(stroke_.program.id());
  gl::BindVertexArray(stroke_.vertexArray.id());
  upload(stroke_.buffer, strokes_);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(strokes_.size()));
  strokes_.clear();
}

void Renderer::flushShapes() {
  if (shapes_.empty()) return;
  gl::UseProgram(shape_.program.id());
  gl::BindVertexArray(shape_.vertexArray.id());
  upload(shape_.buffer, shapes_);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(shapes_.size()));
  shapes_.clear();
}

void Renderer::drawView(const frame::View& view) {
  const frame::PixelRect& r = view.camera.viewport;
  // GL's scissor box counts rows from the bottom.
  gl::Scissor(static_cast<GLint>(r.x), static_cast<GLint>(height() - r.y - r.height),
              static_cast<GLsizei>(r.width), static_cast<GLsizei>(r.height));
  // Shapes keep their order: a batch is drawn whenever the kind changes. A
  // shape without a case here does not compile (no silent skip).
  for (const frame::Shape& shape : view.shapes) {
    std::visit(Overloaded{
                   [&](const frame::Polyline& line) {
                     flushShapes();
                     appendPolyline(line, view.camera, strokes_);
                   },
                   [&](const frame::Ellipse& ellipse) {
                     flushStrokes();
                     appendEllipse(ellipse, view.camera, shapes_);
                   },
                   [&](const frame::Box& box) {
                     flushStrokes();
                     appendBox(box, view.camera, shapes_);
                   },
                   [&](const frame::Polygon& polygon) {
                     flushShapes();
                     appendPolygon(polygon, view.camera, strokes_);
                   },
                   // Markers and arrows mix strokes and shapes: drawn at once, in order.
                   [&](const frame::Marker& marker) {
                     flushShapes();
                     flushStrokes();
                     appendMarker(marker, view.camera, strokes_, shapes_);
                     flushStrokes();
                     flushShapes();
                   },
                   [&](const frame::Arrow& arrow) {
                     flushShapes();
                     flushStrokes();
                     appendArrow(arrow, view.camera, strokes_, shapes_);
                     flushStrokes();
                     flushShapes();
                   },
               },
               shape);
  }
  flushStrokes();
  flushShapes();
}

void Renderer::drawLabels(const std::vector<frame::Label>& labels) {
  std::vector<TextVertex> vertices;
  for (const frame::Label& label : labels) {
    const frame::Color& c = label.color;
    for (const PlacedGlyph& g : layoutLabel(atlas_, label)) {
      const TextVertex quad[6] = {{g.x0, g.y0, g.u0, g.v0, c.r, c.g, c.b, c.a},
                                  {g.x1, g.y0, g.u1, g.v0, c.r, c.g, c.b, c.a},
                                  {g.x1, g.y1, g.u1, g.v1, c.r, c.g, c.b, c.a},
                                  {g.x0, g.y0, g.u0, g.v0, c.r, c.g, c.b, c.a},
                                  {g.x1, g.y1, g.u1, g.v1, c.r, c.g, c.b, c.a},
                                  {g.x0, g.y1, g.u0, g.v1, c.r, c.g, c.b, c.a}};
      vertices.insert(vertices.end(), std::begin(quad), std::end(quad));
    }
  }
  if (vertices.empty()) return;
  gl::ActiveTexture(GL_TEXTURE0);
  gl::BindTexture(GL_TEXTURE_2D, atlasTexture_.id());
  if (atlas_.takeDirty()) {
    gl::TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas_.side(), atlas_.side(), GL_RED,
                      GL_UNSIGNED_BYTE, atlas_.pixels().data());
  }
  gl::UseProgram(text_.program.id());
  gl::BindVertexArray(text_.vertexArray.id());
  upload(text_.buffer, vertices);
  gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
}

const std::vector<std::uint8_t>& Renderer::draw(const frame::Frame& frame) {
  context_.makeCurrent();
  if (frame.width != width() || frame.height != height()) {
    throw RenderError("a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      " frame given to a " + std::to_string(width()) + "x" +
                      std::to_string(height()) + " renderer");
  }
  if (msaaFramebuffer_) gl::BindFramebuffer(GL_FRAMEBUFFER, msaaFramebuffer_->id());
  gl::Disable(GL_SCISSOR_TEST);
  gl::ClearColor(frame.background.r, frame.background.g, frame.background.b, 1.0f);
  gl::Clear(GL_COLOR_BUFFER_BIT);
  gl::Enable(GL_SCISSOR_TEST);
  for (const frame::View& view : frame.views) drawView(view);
  gl::Disable(GL_SCISSOR_TEST);
  drawLabels(frame.labels);
  if (msaaFramebuffer_) {
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, msaaFramebuffer_->id());
    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl::BlitFramebuffer(0, 0, width(), height(), 0, 0, width(), height(), GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
    checkError("resolving the multisampled framebuffer");
  }
  // With the default framebuffer the OSMesa buffer holds the frame once GL is done.
  gl::Finish();
  return context_.pixels();
}

}  // namespace spp::render
