# The layers of src/ depend one way (docs/architecture.md); this checks the
# #include lines against that picture, so that a shortcut fails a test:
#   cmake -DSOURCE_DIR=<repo>/src -P check_layers.cmake
# Each folder lists the folders its files may include.
cmake_policy(SET CMP0057 NEW)
set(allowed_util util)
set(allowed_model model util)
set(allowed_integrate integrate model util)
set(allowed_analysis analysis integrate model util)
set(allowed_simulation simulation analysis integrate model util)
set(allowed_output output simulation analysis integrate model util)
set(allowed_frame frame simulation analysis integrate model util)
set(allowed_render render frame simulation analysis integrate model util)
# compare/ reads and compares images and writes its report (spp compare,
# golden images): it stands on output/ (PNG reading), beside frame/ and render/.
set(allowed_compare compare output simulation analysis integrate model util)
set(allowed_scene scene render frame output simulation analysis integrate model util)
set(allowed_pipeline pipeline compare scene render frame output simulation analysis integrate model util)
# The MPI layer (SPP_MPI builds only) sits between the pipeline and the
# command line, which names it under #ifdef SPP_HAVE_MPI.
set(allowed_distributed distributed pipeline compare scene render frame output simulation analysis integrate model util)
set(allowed_cli cli distributed pipeline compare scene render frame output simulation analysis integrate model util)
# The Python module (SPP_PYTHON builds only) stands on the pipeline beside the
# command line, naming neither it nor the MPI layer; only it knows of Python.
set(allowed_python python pipeline compare scene render frame output simulation analysis integrate model util)

# toml++ is compiled in the scene layer only, through its private headers.
set(toml_headers "scene/table_reader.h" "scene/toml_document.h")

set(failures "")
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/*.h ${SOURCE_DIR}/*.cpp)
foreach(file IN LISTS files)
  string(REGEX MATCH "^[^/]+" layer "${file}")
  if(NOT DEFINED allowed_${layer})
    list(APPEND failures "${file}: the folder ${layer} is not in the layer picture")
    continue()
  endif()
  # A forward declaration names another layer as an include does: a file
  # may open only the namespaces of the layers it may include.
  file(STRINGS ${SOURCE_DIR}/${file} namespaces REGEX "^[ \t]*namespace (spp::)?[a-z_]+[ \t]*{")
  foreach(line IN LISTS namespaces)
    string(REGEX MATCH "namespace (spp::)?([a-z_]+)" _ "${line}")
    set(target ${CMAKE_MATCH_2})
    if(DEFINED allowed_${target} AND NOT target IN_LIST allowed_${layer})
      list(APPEND failures "${file}: ${layer}/ may not name ${target}/ (${line})")
    endif()
  endforeach()
  file(STRINGS ${SOURCE_DIR}/${file} lines REGEX "^#include [\"<]")
  foreach(line IN LISTS lines)
    if(line MATCHES "^#include \"([^/\"]+)/")
      set(target ${CMAKE_MATCH_1})
      if(NOT target IN_LIST allowed_${layer})
        list(APPEND failures "${file}: ${layer}/ may not include ${target}/ (${line})")
      endif()
      # render/ reaches the scene layer only through its header without GL.
      if(layer STREQUAL "scene" AND target STREQUAL "render"
         AND NOT line MATCHES "render/antialias.h")
        list(APPEND failures "${file}: the scene layer names only render/antialias.h (${line})")
      endif()
    endif()
    if(line MATCHES "[<\"](pybind11/|Python\\.h)" AND NOT layer STREQUAL "python")
      list(APPEND failures "${file}: Python outside the python layer (${line})")
    endif()
    if(line MATCHES "toml\\+\\+" AND NOT layer STREQUAL "scene")
      list(APPEND failures "${file}: toml++ outside the scene layer (${line})")
    endif()
    foreach(private IN LISTS toml_headers)
      if(line MATCHES "\"${private}\"" AND NOT (layer STREQUAL "scene" AND
                                                 (file MATCHES "\\.cpp$" OR file IN_LIST toml_headers)))
        list(APPEND failures "${file}: ${private} is the scene layer's own (${line})")
      endif()
    endforeach()
    if(line MATCHES "GL/" AND NOT layer STREQUAL "render")
      list(APPEND failures "${file}: GL outside the render layer (${line})")
    endif()
    # cairo draws the vector figures in render/ and is named nowhere else.
    if(line MATCHES "^#include <cairo" AND NOT layer STREQUAL "render")
      list(APPEND failures "${file}: cairo outside the render layer (${line})")
    endif()
  endforeach()
endforeach()

list(LENGTH failures count)
if(count GREATER 0)
  list(JOIN failures "\n" text)
  message(FATAL_ERROR "${count} include(s) against the layers:\n${text}")
endif()
list(LENGTH files checked)
message(STATUS "layers: ${checked} files, every include within its layer's reach")
