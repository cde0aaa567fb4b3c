#pragma once

// GL entry points, loaded through OSMesaGetProcAddress after a context exists
// (the render layer never links libGL: with both, every GL call silently does
// nothing). Call as gl::Clear(...), gl::DrawArrays(...). The prototypes that
// decltype needs come from GL_GLEXT_PROTOTYPES, defined for the whole target
// (GL/osmesa.h includes GL/gl.h too, and whichever comes first decides).
#include <GL/gl.h>
#include <GL/glext.h>

#define SPP_GL_FUNCTIONS(X)                                                                        \
  X(ActiveTexture)                                                                                 \
  X(AttachShader)                                                                                  \
  X(BindBuffer)                                                                                    \
  X(BindFramebuffer)                                                                               \
  X(BindRenderbuffer)                                                                              \
  X(BindTexture)                                                                                   \
  X(BindVertexArray)                                                                               \
  X(BlendFuncSeparate)                                                                             \
  X(BlitFramebuffer)                                                                               \
  X(BufferData)                                                                                    \
  X(CheckFramebufferStatus)                                                                        \
  X(Clear)                                                                                         \
  X(ClearColor) X(CompileShader) X(CreateProgram) X(CreateShader) X(DeleteBuffers)                 \
      X(DeleteFramebuffers) X(DeleteProgram) X(DeleteRenderbuffers) X(DeleteShader)                \
          X(DeleteTextures) X(DeleteVertexArrays) X(Disable) X(DrawArrays) X(Enable)               \
              X(EnableVertexAttribArray) X(Finish) X(FramebufferRenderbuffer) X(GenBuffers)        \
                  X(GenFramebuffers) X(GenRenderbuffers) X(GenTextures) X(GenVertexArrays)         \
                      X(GetError) X(GetIntegerv) X(GetProgramInfoLog) X(GetProgramiv)              \
                          X(GetShaderInfoLog) X(GetShaderiv) X(GetString) X(GetUniformLocation)    \
                              X(LinkProgram) X(MinSampleShading) X(PixelStorei)                    \
                                  X(RenderbufferStorageMultisample) X(Scissor) X(ShaderSource)     \
                                      X(TexImage2D) X(TexParameteri) X(TexSubImage2D) X(Uniform1f) \
                                          X(Uniform1i) X(Uniform2f) X(UseProgram)                  \
                                              X(VertexAttribPointer) X(Viewport)

namespace spp::render::gl {

#define SPP_GL_DECLARE(name) extern decltype(&::gl##name) name;
SPP_GL_FUNCTIONS(SPP_GL_DECLARE)
#undef SPP_GL_DECLARE

// Resolves every entry point; throws RenderError naming the first one missing.
void load();

}  // namespace spp::render::gl
