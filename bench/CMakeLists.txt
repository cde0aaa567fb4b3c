find_package(benchmark REQUIRED)

# Built by default, never run by the tests: speed is measured here, asserted nowhere.
add_executable(spp_bench bench_integrators.cpp)
target_link_libraries(spp_bench PRIVATE spp_output spp_scene benchmark::benchmark spp_warnings)
target_compile_definitions(spp_bench PRIVATE SPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(spp_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(spp_bench_render bench_render.cpp)
target_link_libraries(spp_bench_render PRIVATE spp_pipeline benchmark::benchmark spp_warnings)
target_compile_definitions(spp_bench_render PRIVATE SPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(spp_bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The sweep against its reference table: a plain program, one run of the sweep.
add_executable(spp_bench_sweep bench_sweep.cpp)
target_link_libraries(spp_bench_sweep PRIVATE spp_pipeline spp_warnings)
target_compile_definitions(spp_bench_sweep PRIVATE SPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(spp_bench_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Every figure of the README's performance table in one run (bench/bench_all.py).
add_custom_target(bench
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/bench_all.py --build ${PROJECT_BINARY_DIR} --memory --markdown
  DEPENDS spp spp_bench
  USES_TERMINAL)

# The messages' cost under mpirun -n 2 (docs/mpi.md's cost model).
if(SPP_WITH_MPI)
  add_executable(spp_bench_mpi bench_mpi.cpp)
  target_link_libraries(spp_bench_mpi PRIVATE spp_distributed spp_warnings)
  set_target_properties(spp_bench_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
