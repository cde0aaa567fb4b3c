#pragma once

#include <string_view>

#include "render/gl_objects.h"

namespace spp::render {

// Compiles and links two embedded shaders into a program; throws RenderError
// with the shader's file name and GL's info log when either step fails.
// The files carry no #version: "#version 330 core" is prepended (and #line 1,
// so that the log's line numbers are the file's).
Program buildProgram(std::string_view vertexName, std::string_view fragmentName);

// The same from source text, for tests of the failure path.
Program buildProgramFromSource(std::string_view vertexName, std::string_view vertexText,
                               std::string_view fragmentName, std::string_view fragmentText);

}  // namespace spp::render
