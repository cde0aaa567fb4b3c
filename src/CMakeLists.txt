# Layers, each a library that depends only on the ones above it:
#   spp_physics    model, integrate, analysis  (Eigen only: no I/O, no GL)
#   spp_scene      scene files                 (+ toml++)
#   spp_simulation scene -> sampled trajectory
#   spp_output     CSV, atomic files, progress
#   spp            the command line            (+ CLI11)

add_library(spp_physics STATIC
  model/cubic.cpp
  model/full_model.cpp
  model/polar_view.cpp
  model/reduced_model.cpp
  analysis/analytic.cpp
  analysis/stability.cpp
)
target_include_directories(spp_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spp_physics PUBLIC Eigen3::Eigen spp_fp PRIVATE spp_warnings)

add_library(spp_scene STATIC
  scene/input_error.cpp
  scene/overrides.cpp
  scene/scene_loader.cpp
  scene/table_reader.cpp
)
target_link_libraries(spp_scene PUBLIC spp_physics tomlplusplus::tomlplusplus PRIVATE spp_warnings)

add_library(spp_simulation STATIC
  simulation/run.cpp
)
target_link_libraries(spp_simulation PUBLIC spp_scene PRIVATE spp_warnings)

add_library(spp_output STATIC
  output/atomic_file.cpp
  output/csv_writer.cpp
  output/progress.cpp
)
target_link_libraries(spp_output PUBLIC spp_simulation PRIVATE spp_warnings)

add_library(spp_cli STATIC
  cli/app.cpp
  cli/simulate_command.cpp
)
target_link_libraries(spp_cli PUBLIC spp_output CLI11::CLI11 PRIVATE spp_warnings)
target_compile_definitions(spp_cli PRIVATE SPP_VERSION="${PROJECT_VERSION}")

add_executable(spp cli/main.cpp)
# At the top of the build tree, so that build/spp is the program.
set_target_properties(spp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(spp PRIVATE spp_cli spp_warnings)
