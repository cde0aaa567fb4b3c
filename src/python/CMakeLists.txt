# import spp: the compiled module _core and the package around it, laid out
# in the build tree as an installed package is (build/python/spp/), so that
# PYTHONPATH=build/python imports it without installing.
set(SPP_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/spp)

# No link-time optimization (pybind11's default where this is unset): the
# libraries it links are compiled without, and its link step only warns.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(spp_python MODULE
  analysis_bindings.cpp
  errors.cpp
  interruptible.cpp
  module.cpp
  render_bindings.cpp
  scene_bindings.cpp
  sweep_bindings.cpp
  trajectory.cpp
)
target_include_directories(spp_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(spp_python PRIVATE spp_pipeline spp_warnings)
# Named by the package when another interpreter imports it and lacks numpy.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/built_for.h
     CONTENT "#define SPP_PYTHON_BUILT_FOR \"${Python_EXECUTABLE} (Python ${Python_VERSION})\"\n")
target_include_directories(spp_python PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(spp_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${SPP_PYTHON_PACKAGE})

# The pure-Python half, copied beside the module whenever it changes.
set(SPP_PYTHON_FILES __init__.py __init__.pyi _tables.py _toml.py py.typed)
set(SPP_PYTHON_COPIES)
foreach(file ${SPP_PYTHON_FILES})
  add_custom_command(OUTPUT ${SPP_PYTHON_PACKAGE}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different
                             ${CMAKE_CURRENT_SOURCE_DIR}/spp/${file} ${SPP_PYTHON_PACKAGE}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spp/${file})
  list(APPEND SPP_PYTHON_COPIES ${SPP_PYTHON_PACKAGE}/${file})
endforeach()
add_custom_target(spp_python_files ALL DEPENDS ${SPP_PYTHON_COPIES})
add_dependencies(spp_python spp_python_files)

# Where the interpreter it was built for looks under the install prefix:
# Debian's python3 reads /usr/lib/python3/dist-packages for the prefix /usr
# and /usr/local/lib/python3.X/dist-packages for /usr/local.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('purelib'))"
                OUTPUT_VARIABLE SPP_PYTHON_PURELIB OUTPUT_STRIP_TRAILING_WHITESPACE)
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr" AND SPP_PYTHON_PURELIB MATCHES "dist-packages$")
  set(SPP_PYTHON_DEFAULT_DIR lib/python3/dist-packages)
elseif(SPP_PYTHON_PURELIB MATCHES "dist-packages$")
  set(SPP_PYTHON_DEFAULT_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
else()
  set(SPP_PYTHON_DEFAULT_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
endif()
set(SPP_PYTHON_INSTALL_DIR ${SPP_PYTHON_DEFAULT_DIR} CACHE STRING
    "Where cmake --install puts the spp package, below the prefix")
message(STATUS "spp: cmake --install puts the Python package in "
               "${CMAKE_INSTALL_PREFIX}/${SPP_PYTHON_INSTALL_DIR}/spp")
install(TARGETS spp_python LIBRARY DESTINATION ${SPP_PYTHON_INSTALL_DIR}/spp)
list(TRANSFORM SPP_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/spp/)
install(FILES ${SPP_PYTHON_FILES} DESTINATION ${SPP_PYTHON_INSTALL_DIR}/spp)
