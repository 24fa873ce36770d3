# The Python reader (lib/python/stride) against the tools: stride.read gives the frames and
# values `frames cat --json` prints, stride.series the columns of `frames csv`. Run with Debian's
# python3 (STRIDE_PYTHON) on the package as built in build/python.
if(NOT TARGET stride_python OR NOT TARGET frames OR NOT TARGET simulate)
  return()
endif()
add_test(NAME stride_python_reader
  COMMAND ${STRIDE_PYTHON} -m unittest -v test_reader
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(stride_python_reader PROPERTIES LABELS "python" TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${STRIDE_PYTHON_DIR};FRAMES=$<TARGET_FILE:frames>;SIMULATE=$<TARGET_FILE:simulate>;STRIDE_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
