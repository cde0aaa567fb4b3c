#include "render/shader_program.h"

#include <string>
#include <vector>

#include "render/render_error.h"
#include "render/shader_sources.h"

namespace spp::render {
namespace {

std::string_view findSource(std::string_view name) {
  for (const ShaderSource& s : shaderSources()) {
    if (s.name == name) return s.text;
  }
  throw RenderError("no embedded shader named " + std::string(name));
}

// GL's log without its trailing newlines, on one line.
std::string oneLine(std::string log) {
  for (char& c : log) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!log.empty() && (log.back() == ' ' || log.back() == '\0')) log.pop_back();
  return log;
}

Shader compile(GLenum stage, std::string_view name, std::string_view text) {
  const std::string source = "#version 330 core\n#line 1\n" + std::string(text);
  Shader shader(gl::CreateShader(stage));
  if (shader.id() == 0) throw RenderError("glCreateShader failed for " + std::string(name));
  const char* pointer = source.c_str();
  gl::ShaderSource(shader.id(), 1, &pointer, nullptr);
  gl::CompileShader(shader.id());
  GLint ok = GL_FALSE;
  gl::GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl::GetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl::GetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw RenderError("shader " + std::string(name) + " does not compile: " + oneLine(log));
  }
  return shader;
}

}  // namespace

Program buildProgramFromSource(std::string_view vertexName, std::string_view vertexText,
                               std::string_view fragmentName, std::string_view fragmentText) {
  const Shader vertex = compile(GL_VERTEX_SHADER, vertexName, vertexText);
  const Shader fragment = compile(GL_FRAGMENT_SHADER, fragmentName, fragmentText);
  Program program;
  gl::AttachShader(program.id(), vertex.id());
  gl::AttachShader(program.id(), fragment.id());
  gl::LinkProgram(program.id());
  GLint ok = GL_FALSE;
  gl::GetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl::GetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl::GetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw RenderError("shaders " + std::string(vertexName) + " + " + std::string(fragmentName) +
                      " do not link: " + oneLine(log));
  }
  return program;
}

Program buildProgram(std::string_view vertexName, std::string_view fragmentName) {
  return buildProgramFromSource(vertexName, findSource(vertexName), fragmentName,
                                findSource(fragmentName));
}

}  // namespace spp::render
