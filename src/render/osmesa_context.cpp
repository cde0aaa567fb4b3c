#include "render/osmesa_context.h"

#include <cstdlib>
#include <cstring>
#include <utility>

#include "render/gl_api.h"
#include "render/render_error.h"

namespace spp::render {
namespace {

// Mesa segfaults inside context creation for a GALLIUM_DRIVER it does not
// know; refuse such a value first.
void checkGalliumDriver() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (driver == nullptr || *driver == '\0') return;
  for (const char* known : {"llvmpipe", "softpipe"}) {
    if (std::strcmp(driver, known) == 0) return;
  }
  throw RenderError(std::string("GALLIUM_DRIVER=") + driver +
                    " is not a software driver OSMesa offers here (llvmpipe, softpipe)");
}

}  // namespace

OsMesaContext::OsMesaContext(int width, int height)
    : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height * 4) {
  checkGalliumDriver();
  // 4.5 core is what llvmpipe offers here (4.6 returns NULL); 3.3 is all the
  // shaders need, which softpipe offers too.
  for (const int minor : {5, 3}) {
    const int major = minor == 5 ? 4 : 3;
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              major,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              minor,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ != nullptr) break;
  }
  if (context_ == nullptr) {
    throw RenderError("OSMesaCreateContextAttribs could not create an OpenGL 3.3+ core context");
  }
  try {
    makeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
  gl::load();
}

void OsMesaContext::makeCurrent() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " buffer");
  }
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

OsMesaContext::OsMesaContext(OsMesaContext&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      width_(other.width_),
      height_(other.height_),
      pixels_(std::move(other.pixels_)) {}

std::string glVersion() {
  const OsMesaContext context(16, 16);
  return context.description();
}

std::string OsMesaContext::description() const {
  auto text = [](GLenum name) {
    const GLubyte* s = gl::GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

}  // namespace spp::render
