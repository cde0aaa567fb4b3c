# Writes OUTPUT, a C++ source holding every shader of SHADER_DIR as a string, so
# that the spp binary runs from any folder. Run at build time (cmake -P), so an
# edited shader is embedded again.
file(GLOB SOURCES "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.frag")
list(SORT SOURCES)
set(body "")
foreach(path IN LISTS SOURCES)
  get_filename_component(name "${path}" NAME)
  file(READ "${path}" text)
  string(APPEND body "    {\"${name}\", R\"spp_glsl(${text})spp_glsl\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
"// Generated from shaders/ by cmake/embed_shaders.cmake: do not edit.\n"
"#include \"render/shader_sources.h\"\n\n"
"namespace spp::render {\n\n"
"const std::vector<ShaderSource>& shaderSources() {\n"
"  static const std::vector<ShaderSource> sources = {\n${body}  };\n"
"  return sources;\n"
"}\n\n"
"}  // namespace spp::render\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
