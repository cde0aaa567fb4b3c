cmake_minimum_required(VERSION 3.25)
project(spp VERSION 0.1.0
        DESCRIPTION "A deformable self-propelled particle under external forcing"
        LANGUAGES CXX)

# Release unless the user asks otherwise: the integrators are the product.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SPP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SPP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPP_BUILD_FUZZERS "Build the libFuzzer target over scene input (clang only)" OFF)
# Sweeps, basins and renders shared by the ranks of an MPI job (src/distributed,
# docs/mpi.md): AUTO builds it when MPI is found, ON requires MPI, OFF leaves
# it out. The one-machine build needs nothing of MPI.
set(SPP_MPI AUTO CACHE STRING "Build the MPI layer (mpirun -n N spp diagram|basins|render): AUTO, ON or OFF")
set_property(CACHE SPP_MPI PROPERTY STRINGS AUTO ON OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
# Vector figures (PDF, SVG, EPS): cairo with its FreeType fonts.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg cairo-ps cairo-ft)
if(SPP_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
  set(SPP_WITH_MPI ${MPI_CXX_FOUND})
elseif(SPP_MPI)
  # Asked for explicitly, so missing MPI is an error rather than a quiet
  # one-machine build (Debian: libopenmpi-dev openmpi-bin).
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(SPP_WITH_MPI ON)
else()
  set(SPP_WITH_MPI OFF)
endif()
if(SPP_WITH_MPI)
  message(STATUS "spp: the MPI layer is built (SPP_MPI=${SPP_MPI}; MPI ${MPI_CXX_VERSION})")
else()
  message(STATUS "spp: one-machine build, no MPI layer (SPP_MPI=${SPP_MPI})")
endif()
# The Python module (import spp: src/python, docs/python.md): AUTO builds it
# when an interpreter with its headers and pybind11 are found, ON requires
# them, OFF leaves it out. Debian's own /usr/bin/python3 is preferred over
# whatever python3 comes first on PATH (pyenv, a venv), since the module is
# installed where that one looks; -DPython_EXECUTABLE=... chooses another.
set(SPP_PYTHON AUTO CACHE STRING "Build the Python module (import spp): AUTO, ON or OFF")
set_property(CACHE SPP_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(SPP_PYTHON STREQUAL "AUTO" AND (SPP_SANITIZE OR SPP_BUILD_FUZZERS))
  # An ASan-instrumented extension cannot be loaded into an uninstrumented
  # interpreter: the sanitizer builds leave the module out unless asked.
  set(SPP_WITH_PYTHON OFF)
  message(STATUS "spp: no Python module in a sanitizer build (SPP_PYTHON=AUTO)")
elseif(SPP_PYTHON STREQUAL "AUTO" OR SPP_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  if(SPP_PYTHON STREQUAL "AUTO")
    find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
    if(Python_FOUND)
      find_package(pybind11 2.6 CONFIG QUIET)
    endif()
    set(SPP_WITH_PYTHON OFF)
    if(Python_FOUND AND pybind11_FOUND)
      set(SPP_WITH_PYTHON ON)
    endif()
  else()
    # Asked for explicitly (Debian: python3-dev pybind11-dev).
    find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.6 CONFIG REQUIRED)
    set(SPP_WITH_PYTHON ON)
  endif()
  if(SPP_WITH_PYTHON)
    message(STATUS "spp: the Python module is built for ${Python_EXECUTABLE} "
                   "(Python ${Python_VERSION}, pybind11 ${pybind11_VERSION}; SPP_PYTHON=${SPP_PYTHON})")
  else()
    message(STATUS "spp: no Python module (SPP_PYTHON=${SPP_PYTHON}; Python found: "
                   "${Python_FOUND} at ${Python_EXECUTABLE}, pybind11 found: ${pybind11_FOUND})")
  endif()
else()
  set(SPP_WITH_PYTHON OFF)
  message(STATUS "spp: no Python module (SPP_PYTHON=${SPP_PYTHON})")
endif()
set(SPP_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "DejaVu Sans, as Debian's fonts-dejavu-core installs it")

# Every spp target links these two: warnings, and floating-point settings that
# keep results identical between builds (no fused multiply-add contraction, as
# in Box2D's determinism setup).
add_library(spp_warnings INTERFACE)
target_compile_options(spp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${SPP_WARNINGS_AS_ERRORS}>:-Werror>
                       # GCC 12 reports std::string concatenation as overlapping
                       # memcpy at -O2 (its bug 105651): noise, not a finding.
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
add_library(spp_fp INTERFACE)
target_compile_options(spp_fp INTERFACE -ffp-contract=off)
if(SPP_SANITIZE)
  # float-cast-overflow is not part of GCC's "undefined": a double beyond an
  # int's range cast to it is exactly the bug that unchecked counts make.
  set(SPP_SANITIZERS address,undefined,float-cast-overflow)
  target_compile_options(spp_warnings INTERFACE -fsanitize=${SPP_SANITIZERS}
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(spp_warnings INTERFACE -fsanitize=${SPP_SANITIZERS})
  # GCC 12 with the sanitizers' instrumentation reports std::optional and
  # std::function members as maybe uninitialized where they are not (its
  # bugs 105562, 107919); the Release build keeps the warning.
  target_compile_options(spp_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()

add_subdirectory(src)

if(SPP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SPP_BUILD_FUZZERS)
  # Every library is instrumented for coverage; only the target links libFuzzer's main.
  target_compile_options(spp_warnings INTERFACE -fsanitize=fuzzer-no-link)
  add_subdirectory(tests/fuzz)
endif()

install(TARGETS spp RUNTIME DESTINATION bin)
