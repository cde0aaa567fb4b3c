# The libFuzzer target (clang only): cmake -DSPP_BUILD_FUZZERS=ON with
# CXX=clang++-14; scripts/fuzz.sh builds and runs it.
add_executable(scene_fuzzer scene_fuzzer.cpp)
target_link_libraries(scene_fuzzer PRIVATE spp_scene spp_warnings)
target_compile_definitions(scene_fuzzer PRIVATE SPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(scene_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(scene_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer)
