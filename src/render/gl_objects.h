#pragma once

#include <utility>

#include "render/gl_api.h"

namespace spp::render {

// A GL object name owned by value: move-only, deleted once by its destructor
// if still live, handed over by release().
template <class Traits>
class GlObject {
 public:
  GlObject() : id_(Traits::create()) {}
  explicit GlObject(GLuint id) : id_(id) {}
  ~GlObject() {
    if (id_ != 0) Traits::destroy(id_);
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      if (id_ != 0) Traits::destroy(id_);
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GLuint id() const { return id_; }
  GLuint release() { return std::exchange(id_, 0); }

 private:
  GLuint id_;
};

#define SPP_GL_GEN_TRAITS(Name, gen, del)               \
  struct Name##Traits {                                 \
    static GLuint create() {                            \
      GLuint id = 0;                                    \
      gl::gen(1, &id);                                  \
      return id;                                        \
    }                                                   \
    static void destroy(GLuint id) { gl::del(1, &id); } \
  };                                                    \
  using Name = GlObject<Name##Traits>;

SPP_GL_GEN_TRAITS(Buffer, GenBuffers, DeleteBuffers)
SPP_GL_GEN_TRAITS(VertexArray, GenVertexArrays, DeleteVertexArrays)
SPP_GL_GEN_TRAITS(Texture, GenTextures, DeleteTextures)
SPP_GL_GEN_TRAITS(Framebuffer, GenFramebuffers, DeleteFramebuffers)
SPP_GL_GEN_TRAITS(Renderbuffer, GenRenderbuffers, DeleteRenderbuffers)
#undef SPP_GL_GEN_TRAITS

struct ProgramTraits {
  static GLuint create() { return gl::CreateProgram(); }
  static void destroy(GLuint id) { gl::DeleteProgram(id); }
};
using Program = GlObject<ProgramTraits>;

struct ShaderTraits {
  static GLuint create() { return 0; }  // made by compileShader(), which knows the stage
  static void destroy(GLuint id) { gl::DeleteShader(id); }
};
using Shader = GlObject<ShaderTraits>;

}  // namespace spp::render
