find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per layer, mirroring src/. Tests that run the spp program are
# labelled "cli"; none of them needs a display or a GPU.
function(spp_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main spp_warnings)
  target_compile_definitions(${name} PRIVATE
    SPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPP_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
  # One label a test: the discovered tests' properties pass through a script
  # that splits lists ("render;gl" would label "render" only). Labels are
  # matched as regular expressions, so "render-gl" answers both -L render and
  # -L gl (and -LE gl leaves it out).
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABELS} DISCOVERY_TIMEOUT 60)
endfunction()

spp_test(util_tests
  SOURCES util/worker_pool_test.cpp
  LIBS spp_util LABELS util)

# The fuzzer's findings, replayed with every build.
spp_test(fuzz_replay_tests
  SOURCES fuzz/fuzz_replay_test.cpp
  LIBS spp_scene LABELS scene)

spp_test(model_tests
  SOURCES model/cubic_test.cpp model/full_model_test.cpp model/polar_view_test.cpp
          model/polar_model_test.cpp model/reduced_model_test.cpp
  LIBS spp_physics LABELS model)

spp_test(integrate_tests
  SOURCES integrate/rk4_test.cpp integrate/dopri5_test.cpp integrate/checkpoint_test.cpp
  LIBS spp_physics LABELS integrate)

spp_test(simulation_tests
  SOURCES simulation/run_checkpoint_test.cpp
  LIBS spp_simulation LABELS simulation)

spp_test(analysis_tests
  SOURCES analysis/analytic_test.cpp analysis/stability_test.cpp analysis/phase_fixed_points_test.cpp
          analysis/motion_classifier_test.cpp analysis/winding_bound_test.cpp
          analysis/drift_angle_test.cpp analysis/equilibrium_continuation_test.cpp
          analysis/hopf_curve_test.cpp
          analysis/orbit_continuation_test.cpp analysis/orbit_lines_test.cpp
          analysis/orbit_branch_points_test.cpp analysis/period_doubling_test.cpp
          analysis/reduced_continuation_test.cpp analysis/saddle_loop_test.cpp
  LIBS spp_simulation LABELS analysis)

spp_test(scene_tests
  SOURCES scene/scene_loader_test.cpp scene/overrides_test.cpp scene/shipped_scenes_test.cpp
          scene/sweep_diagram_test.cpp scene/parameter_docs_test.cpp
  LIBS spp_scene LABELS scene)

spp_test(cli_tests
  SOURCES cli/simulate_cli_test.cpp cli/render_cli_test.cpp cli/classify_cli_test.cpp cli/diagram_cli_test.cpp
          cli/compare_cli_test.cpp cli/reliability_cli_test.cpp
          cli/bad_input_test.cpp cli/everyday_cli_test.cpp cli/sweep_table_cli_test.cpp
          cli/run_folder_cli_test.cpp cli/continue_cli_test.cpp cli/trace_cli_test.cpp
          cli/vector_figure_cli_test.cpp cli/daily_use_cli_test.cpp
  LIBS spp_physics spp_compare PNG::PNG LABELS cli-gl)
target_compile_definitions(cli_tests PRIVATE SPP_EXECUTABLE="$<TARGET_FILE:spp>")
add_dependencies(cli_tests spp)

spp_test(output_tests
  SOURCES output/csv_writer_test.cpp output/growing_file_test.cpp output/yuv420_test.cpp
  LIBS spp_output LABELS output)

spp_test(frame_tests
  SOURCES frame/particle_view_test.cpp frame/phase_portrait_test.cpp frame/phase_diagram_test.cpp frame/math_text_test.cpp
          frame/bifurcation_diagram_test.cpp frame/region_outline_test.cpp
          frame/trace_figure_test.cpp frame/basins_figure_test.cpp
  LIBS spp_frame LABELS frame)

spp_test(render_tests
  SOURCES render/tessellate_test.cpp render/glyph_atlas_test.cpp render/vector_figure_test.cpp
          render/vector_paths_test.cpp
  LIBS spp_render LABELS render)

# Needs a GL context (OSMesa's llvmpipe, no display or GPU): label "gl".
spp_test(render_gl_tests
  SOURCES render/renderer_gl_test.cpp render/vector_roundtrip_gl_test.cpp
  LIBS spp_render spp_compare PNG::PNG LABELS render-gl)

spp_test(compare_tests
  SOURCES compare/image_compare_test.cpp
  LIBS spp_compare LABELS compare)

spp_test(pipeline_tests
  SOURCES pipeline/classify_run_test.cpp pipeline/basins_test.cpp pipeline/early_classify_test.cpp
          pipeline/boundary_refinement_test.cpp pipeline/computed_lines_test.cpp
          pipeline/followed_lines_test.cpp pipeline/special_point_lines_test.cpp
          pipeline/reduced_lines_test.cpp pipeline/portrait_figure_test.cpp
  LIBS spp_pipeline LABELS pipeline)

# The render loop taken up at checkpoints, against the loop from t = 0: needs
# a GL context, as render_gl_tests do.
spp_test(pipeline_gl_tests
  SOURCES pipeline/render_checkpoint_test.cpp
  LIBS spp_pipeline LABELS pipeline-gl)

# The MPI build only: spp under mpirun -n 2 against one process, and the
# messages' format. Label "mpi"; mpirun runs on this machine, no cluster.
if(SPP_WITH_MPI)
  spp_test(mpi_tests
    SOURCES mpi/wire_test.cpp mpi/mpi_cli_test.cpp
    LIBS spp_distributed LABELS mpi)
  target_compile_definitions(mpi_tests PRIVATE SPP_EXECUTABLE="$<TARGET_FILE:spp>"
                             SPP_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_tests spp)
endif()

# The layers depend one way: every #include of src/ within its layer's reach.
add_test(NAME architecture.Layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)
set_tests_properties(architecture.Layers PROPERTIES LABELS architecture)
# ... and the check sees a layer named by a forward declaration alone.
add_test(NAME architecture.ForwardDeclarationRefused
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/architecture/forward_declaration
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)
set_tests_properties(architecture.ForwardDeclarationRefused PROPERTIES
                     LABELS architecture
                     PASS_REGULAR_EXPRESSION "output/ may not name frame/")

# Golden images (tests/golden/): made by the spp program, compared by decoded
# pixels. One process runs them all so that one report lists every failure;
# scripts/update_goldens.sh takes the images it leaves in build/golden/actual/.
add_executable(golden_tests golden/golden_test.cpp)
target_include_directories(golden_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(golden_tests PRIVATE spp_compare spp_scene spp_render GTest::gtest spp_warnings)
target_compile_definitions(golden_tests PRIVATE
  SPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPP_GOLDEN_OUT="${PROJECT_BINARY_DIR}/golden"
  SPP_EXECUTABLE="$<TARGET_FILE:spp>")
add_dependencies(golden_tests spp)
add_test(NAME golden COMMAND golden_tests)
set_tests_properties(golden PROPERTIES LABELS "golden;gl;cli" TIMEOUT 600)

# An installed spp renders from any folder.
add_test(NAME install.RendersFromAnotherFolder
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DSCENE=${PROJECT_SOURCE_DIR}/scenes/gravity/zigzag1.toml
                 "-DPYTHON=$<$<BOOL:${SPP_WITH_PYTHON}>:${Python_EXECUTABLE}>"
                 -DPYTHON_DIR=${SPP_PYTHON_INSTALL_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.RendersFromAnotherFolder PROPERTIES LABELS "cli-gl")

# The Python module (SPP_PYTHON), by pytest against the spp program: one
# test, label "python". The package comes from the build tree.
if(SPP_WITH_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE SPP_PYTEST_MISSING OUTPUT_QUIET ERROR_QUIET)
  if(SPP_PYTEST_MISSING)
    message(STATUS "spp: the Python tests are left out: ${Python_EXECUTABLE} lacks pytest or "
                   "numpy (Debian: python3-pytest python3-numpy)")
  else()
    add_test(NAME python
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs
                     ${CMAKE_CURRENT_SOURCE_DIR}/python
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python PROPERTIES
      LABELS python
      TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SPP_EXECUTABLE=$<TARGET_FILE:spp>;SPP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endif()

# Every shipped figure file (scenes/figures/) as a journal takes it: drawn
# as PDF, its fonts embedded, its page the size asked for to 0.1 mm, no word
# under 5 pt and no two words overlapping, no bitmap (poppler-utils reads it
# back; tests/figures/check_figure_pdf.py says how).
find_program(SPP_PYTHON3 python3)
find_program(SPP_PDFFONTS pdffonts)
if(SPP_PYTHON3 AND SPP_PDFFONTS)
  file(GLOB SPP_FIGURE_FILES ${PROJECT_SOURCE_DIR}/scenes/figures/*.toml)
  foreach(figure ${SPP_FIGURE_FILES})
    get_filename_component(name ${figure} NAME_WE)
    set(pdf ${CMAKE_CURRENT_BINARY_DIR}/figures/${name}.pdf)
    add_test(NAME figures.${name}.Pdf
             COMMAND sh -c "\"$1\" figure \"$2\" -o \"$3\" -q && \"$4\" \"$5\" \"$3\" \"$2\""
                     sh $<TARGET_FILE:spp> ${figure} ${pdf} ${SPP_PYTHON3}
                     ${CMAKE_CURRENT_SOURCE_DIR}/figures/check_figure_pdf.py)
    set_tests_properties(figures.${name}.Pdf PROPERTIES LABELS "figures;gl" TIMEOUT 300)
  endforeach()
  # The checks can fail: text at 4.8 pt is found, a page 1 mm narrow too.
  add_test(NAME figures.CheckFindsSmallTextAndAWrongPage
           COMMAND sh -c "\"$1\" portrait \"$2\" -o \"$3\" --scale 0.6 -q && ! \"$4\" \"$5\" \"$3\" 8.6cm && ! \"$4\" \"$5\" \"$3\" 8.5cm 7.3cm"
                   sh $<TARGET_FILE:spp> ${PROJECT_SOURCE_DIR}/scenes/gravity/zigzag1.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/figures/small.pdf ${SPP_PYTHON3}
                   ${CMAKE_CURRENT_SOURCE_DIR}/figures/check_figure_pdf.py)
  set_tests_properties(figures.CheckFindsSmallTextAndAWrongPage PROPERTIES LABELS "figures;gl")
else()
  message(STATUS "spp: the figure PDF checks are left out: no python3 or pdffonts "
                 "(Debian: python3 poppler-utils)")
endif()
