# cmake --install gives a spp that runs from any folder: shaders embedded,
# the font found through fontconfig or at Debian's path.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DSCENE=... -P install_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/elsewhere)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE installed OUTPUT_QUIET)
if(NOT installed EQUAL 0 OR NOT EXISTS ${WORK_DIR}/prefix/bin/spp)
  message(FATAL_ERROR "cmake --install did not give ${WORK_DIR}/prefix/bin/spp")
endif()
# From a folder that holds nothing of the source or build trees.
execute_process(COMMAND ${WORK_DIR}/prefix/bin/spp render ${SCENE} -o frames --size 160x90
                        --set time.duration=0
                WORKING_DIRECTORY ${WORK_DIR}/elsewhere RESULT_VARIABLE rendered
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rendered EQUAL 0 OR NOT EXISTS ${WORK_DIR}/elsewhere/frames/frame_00000.png)
  message(FATAL_ERROR "the installed spp did not render: ${rendered} ${out} ${err}")
endif()
message(STATUS "installed spp rendered from ${WORK_DIR}/elsewhere: ${out}")
# With the Python module (PYTHON, PYTHON_DIR: the interpreter and the folder
# below the prefix), the installed package imports and runs from there too.
if(PYTHON)
  set(package ${WORK_DIR}/prefix/${PYTHON_DIR})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${package} ${PYTHON} -c
                          "import spp; assert spp.__file__.startswith('${package}'); print(spp.classify(spp.load_scene('${SCENE}', **{'time.transient': 100.0}))['motion'])"
                  WORKING_DIRECTORY ${WORK_DIR}/elsewhere RESULT_VARIABLE imported
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT imported EQUAL 0)
    message(FATAL_ERROR "the installed spp package did not run from ${package}: ${out} ${err}")
  endif()
  message(STATUS "installed spp package ran from ${package}: ${out}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
