#include "render/gl_api.h"

#include <GL/osmesa.h>

#include "render/render_error.h"

namespace spp::render::gl {

#define SPP_GL_DEFINE(name) decltype(&::gl##name) name = nullptr;
SPP_GL_FUNCTIONS(SPP_GL_DEFINE)
#undef SPP_GL_DEFINE

void load() {
  // OSMesaGetProcAddress answers non-NULL even for names Mesa lacks, so this
  // catches a broken installation, not a missing feature; features are checked
  // through the context's version.
#define SPP_GL_LOAD(name)                                                    \
  name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress("gl" #name)); \
  if (name == nullptr) throw RenderError("OSMesa has no entry point gl" #name);
  SPP_GL_FUNCTIONS(SPP_GL_LOAD)
#undef SPP_GL_LOAD
}

}  // namespace spp::render::gl
