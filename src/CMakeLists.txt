# Layers, each a library that depends only on the ones above it (see
# docs/architecture.md):
#   spp_util       name tables, the worker pool          (threads only)
#   spp_physics    model, integrate, analysis            (Eigen only: no I/O, no GL)
#   spp_simulation run description -> sampled trajectory
#   spp_output     CSV, PNG (+ libpng), JSON, frame sinks, video, atomic files, progress
#   spp_frame      frame description: samples -> shapes, labels, camera (no GL)
#   spp_render     OSMesa + GLSL renderer, vector figures (+ OSMesa, FreeType, cairo)
#   spp_compare    images compared by decoded pixels, difference images, reports
#   spp_scene      scene and sweep files -> run descriptions and settings (+ toml++,
#                  the only layer that compiles it)
#   spp_pipeline   scenes -> frames, figures, tables on disk
#   spp_distributed the pipeline's sweeps and renders over MPI ranks (SPP_MPI only)
#   spp            the command line                      (+ CLI11)

add_library(spp_util STATIC
  util/stop.cpp
  util/worker_pool.cpp
)
target_include_directories(spp_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spp_util PUBLIC Threads::Threads PRIVATE spp_warnings)

add_library(spp_physics STATIC
  model/cubic.cpp
  model/full_model.cpp
  model/polar_view.cpp
  model/reduced_model.cpp
  analysis/analytic.cpp
  analysis/attractor_watch.cpp
  analysis/motion_classifier.cpp
  analysis/phase_fixed_points.cpp
  analysis/saddle_loop.cpp
  analysis/stability.cpp
  analysis/equilibrium_continuation.cpp
  analysis/orbit_continuation.cpp
  analysis/hopf_curve.cpp
  analysis/winding_bound.cpp
)
target_include_directories(spp_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spp_physics PUBLIC Eigen3::Eigen spp_fp PRIVATE spp_warnings)

add_library(spp_simulation STATIC
  simulation/initial_box.cpp
  simulation/run.cpp
  simulation/stepped_run.cpp
)
target_link_libraries(spp_simulation PUBLIC spp_physics spp_util PRIVATE spp_warnings)

add_library(spp_output STATIC
  output/atomic_file.cpp
  output/classification_json.cpp
  output/csv_writer.cpp
  output/frame_sequence.cpp
  output/growing_file.cpp
  output/json_writer.cpp
  output/output_lock.cpp
  output/output_paths.cpp
  output/png_reader.cpp
  output/png_writer.cpp
  output/progress.cpp
  output/still_image.cpp
  output/video_writer.cpp
  output/yuv420.cpp
)
target_link_libraries(spp_output PUBLIC spp_simulation spp_util PRIVATE PNG::PNG spp_warnings)

# The frame description: simulation samples -> plain shapes, labels, camera. No GL.
add_library(spp_frame STATIC
  frame/animation_frame.cpp
  frame/captions.cpp
  frame/figure_axes.cpp
  frame/force_glyph.cpp
  frame/grid.cpp
  frame/math_text.cpp
  frame/particle_view.cpp
  frame/basins_figure.cpp
  frame/phase_portrait.cpp
  frame/bifurcation_diagram.cpp
  frame/region_outline.cpp
  frame/phase_diagram.cpp
  frame/text_format.cpp
  frame/trace_figure.cpp
  frame/trail.cpp
)
target_link_libraries(spp_frame PUBLIC spp_simulation PRIVATE spp_warnings)

# Shaders are embedded at build time, so that spp runs from any folder.
file(GLOB SPP_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(SPP_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${SPP_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -DOUTPUT=${SPP_EMBEDDED_SHADERS} -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${SPP_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders")

# The only layer that knows GL: OSMesa (never libGL as well), FreeType; and
# cairo, for the same frames as vector figures.
add_library(spp_render STATIC
  render/cairo_document.cpp
  render/cairo_font.cpp
  render/dashes.cpp
  render/gl_api.cpp
  render/glyph_atlas.cpp
  render/osmesa_context.cpp
  render/renderer.cpp
  render/shader_program.cpp
  render/stroke_groups.cpp
  render/tessellate.cpp
  render/vector_figure.cpp
  render/vector_format.cpp
  ${SPP_EMBEDDED_SHADERS}
)
target_include_directories(spp_render PUBLIC ${OSMESA_INCLUDE_DIRS})
target_link_libraries(spp_render PUBLIC spp_frame ${OSMESA_LINK_LIBRARIES} Freetype::Freetype
                      PRIVATE PkgConfig::CAIRO spp_warnings)
target_compile_definitions(spp_render PRIVATE SPP_FONT_PATH="${SPP_FONT_PATH}"
                           PUBLIC GL_GLEXT_PROTOTYPES=1)

# Scene and sweep files into run descriptions and the settings of each layer.
# It names render/antialias.h, a header without GL, so it links spp_frame only.
add_library(spp_scene STATIC
  scene/input_error.cpp
  scene/figure_file.cpp
  scene/figure_length.cpp
  scene/limits.cpp
  scene/overrides.cpp
  scene/resolved_scene.cpp
  scene/scene_loader.cpp
  scene/sweep.cpp
  scene/table_reader.cpp
  scene/toml_document.cpp
)
target_link_libraries(spp_scene PUBLIC spp_frame spp_output PRIVATE tomlplusplus::tomlplusplus spp_warnings)

# Images compared by decoded pixels: spp compare and the golden tests.
add_library(spp_compare STATIC
  compare/compare_files.cpp
  compare/compare_report.cpp
  compare/image_compare.cpp
)
target_link_libraries(spp_compare PUBLIC spp_output PRIVATE spp_warnings)

add_library(spp_pipeline STATIC
  pipeline/basins.cpp
  pipeline/basins_figure.cpp
  pipeline/basins_json.cpp
  pipeline/boundary_refinement.cpp
  pipeline/classify_run.cpp
  pipeline/computed_lines.cpp
  pipeline/followed_lines.cpp
  pipeline/bifurcation_figure.cpp
  pipeline/continuation_run.cpp
  pipeline/scan_continuation.cpp
  pipeline/special_points_file.cpp
  pipeline/early_classify.cpp
  pipeline/diagram_figure.cpp
  pipeline/figure_output.cpp
  pipeline/panel_figure.cpp
  pipeline/vector_still.cpp
  pipeline/frame_timing.cpp
  pipeline/portrait_figure.cpp
  pipeline/reduced_lines.cpp
  pipeline/render_outputs.cpp
  pipeline/render_run.cpp
  pipeline/run_folder.cpp
  pipeline/run_limits.cpp
  pipeline/run_report.cpp
  pipeline/frames_video.cpp
  pipeline/sweep_resume.cpp
  pipeline/sweep_run.cpp
  pipeline/trace_figure.cpp
)
target_link_libraries(spp_pipeline PUBLIC spp_scene spp_render spp_output PRIVATE spp_warnings)
target_compile_definitions(spp_pipeline PRIVATE SPP_VERSION="${PROJECT_VERSION}")

# The ranks of an MPI job sharing sweeps, basins and renders: built only with
# SPP_MPI; the command line reaches it under #ifdef SPP_HAVE_MPI.
if(SPP_WITH_MPI)
  add_library(spp_distributed STATIC
    distributed/farm.cpp
    distributed/peers.cpp
    distributed/render.cpp
    distributed/session.cpp
    distributed/sweeps.cpp
    distributed/wire.cpp
  )
  target_link_libraries(spp_distributed PUBLIC spp_pipeline MPI::MPI_CXX PRIVATE spp_warnings)
  target_compile_definitions(spp_distributed PUBLIC SPP_HAVE_MPI=1)
endif()

add_library(spp_cli STATIC
  cli/app.cpp
  cli/basins_command.cpp
  cli/command.cpp
  cli/figure_command.cpp
  cli/figure_options.cpp
  cli/output_paths.cpp
  cli/classify_command.cpp
  cli/compare_command.cpp
  cli/continue_command.cpp
  cli/diagram_command.cpp
  cli/portrait_command.cpp
  cli/render_command.cpp
  cli/simulate_command.cpp
  cli/trace_command.cpp
  cli/usage_error.cpp
)
target_link_libraries(spp_cli PUBLIC spp_pipeline spp_compare CLI11::CLI11 PRIVATE spp_warnings)
if(SPP_WITH_MPI)
  target_link_libraries(spp_cli PUBLIC spp_distributed)
endif()
target_compile_definitions(spp_cli PRIVATE SPP_VERSION="${PROJECT_VERSION}")

add_executable(spp cli/main.cpp)
# At the top of the build tree, so that build/spp is the program.
set_target_properties(spp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(spp PRIVATE spp_cli spp_warnings)

# import spp: the pipeline as a Python module (SPP_PYTHON; docs/python.md).
if(SPP_WITH_PYTHON)
  # The libraries it links go into a shared object too, so they are compiled
  # position-independent; -fno-semantic-interposition keeps GCC inlining
  # within a library as it does without -fPIC, so that the program runs as
  # fast as before. The tests and the command line keep their own flags.
  foreach(library spp_util spp_physics spp_simulation spp_output spp_frame spp_render
                  spp_scene spp_pipeline)
    set_target_properties(${library} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${library} PRIVATE
                           $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
  endforeach()
  add_subdirectory(python)
endif()
