#pragma once

#include <string_view>
#include <vector>

namespace spp::render {

// The files of shaders/, embedded at build time (cmake/embed_shaders.cmake).
struct ShaderSource {
  std::string_view name;  // "stroke.vert", ...
  std::string_view text;
};
const std::vector<ShaderSource>& shaderSources();

}  // namespace spp::render
