# libFuzzer targets under AddressSanitizer + UBSan (STRIDE_FUZZ=ON, clang; the sanitize preset).
# One .cpp per target; the committed seeds are corpus/<target>/. With STRIDE_FUZZ every object
# of the build (lib/, tools/, tests) is compiled with -fsanitize=fuzzer-no-link (top-level
# CMakeLists.txt), so libFuzzer sees the coverage of the code under test; only these targets
# link libFuzzer's driver and main() (-fsanitize=fuzzer), so every other binary keeps its own
# main (GoogleTest's, a tool's).
if(NOT STRIDE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STRIDE_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
endif()
if(NOT STRIDE_SANITIZE)
  # The coverage callbacks of -fsanitize=fuzzer-no-link come from the sanitizer runtime.
  message(FATAL_ERROR "STRIDE_FUZZ needs STRIDE_SANITIZE=ON")
endif()

# Seconds each target runs in the test suite (CI runs two at a time: ctest -j2).
set(STRIDE_FUZZ_SECONDS 60 CACHE STRING "Seconds of fuzzing per target in the fuzz.* tests")

# stride_add_fuzz(NAME <name> [MAX_LEN <bytes>] [DICT <file>] [LIBS <targets...>] [NO_TEST])
#   builds fuzz_<name> from <name>.cpp and adds the test fuzz.<name> (NO_TEST: built only, for a
#   target with a known open crash, tests/fuzz/open/).
function(stride_add_fuzz)
  cmake_parse_arguments(F "NO_TEST" "NAME;MAX_LEN;DICT" "LIBS" ${ARGN})
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 65536)
  endif()
  foreach(lib IN LISTS F_LIBS)
    if(NOT TARGET ${lib})
      message(STATUS "tests/fuzz: fuzz_${F_NAME} skipped (needs ${lib})")
      return()
    endif()
  endforeach()
  add_executable(fuzz_${F_NAME} ${F_NAME}.cpp)
  target_link_libraries(fuzz_${F_NAME} PRIVATE stride ${F_LIBS})
  target_compile_definitions(fuzz_${F_NAME} PRIVATE STRIDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(fuzz_${F_NAME} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY STRIDE_SANITIZE_TARGETS fuzz_${F_NAME})
  set(dict_args)
  if(F_DICT)
    set(dict_args -dict=${CMAKE_CURRENT_SOURCE_DIR}/${F_DICT})
  endif()
  if(F_NO_TEST)
    return()
  endif()
  add_test(NAME fuzz.${F_NAME}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz.sh $<TARGET_FILE:fuzz_${F_NAME}>
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_NAME} ${CMAKE_CURRENT_BINARY_DIR}/${F_NAME}
            ${STRIDE_FUZZ_SECONDS} -max_len=${F_MAX_LEN} ${dict_args})
  # A target that finds nothing runs STRIDE_FUZZ_SECONDS; the timeout leaves room for loading
  # the corpus and a slow last input.
  math(EXPR timeout "${STRIDE_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${F_NAME} PROPERTIES LABELS "sanitize;fuzz" TIMEOUT ${timeout})
endfunction()

# The stream layer.
stride_add_fuzz(NAME reader)
stride_add_fuzz(NAME json_line MAX_LEN 16384 DICT json.dict)
# Each tool's frame consumer, run as the tool itself (<tool>_objects: everything but main.cpp).
stride_add_fuzz(NAME map_fuse MAX_LEN 131072 LIBS map-fuse_objects)
stride_add_fuzz(NAME map_score MAX_LEN 131072 LIBS map-score_objects)
stride_add_fuzz(NAME footholds MAX_LEN 131072 LIBS footholds_objects)
stride_add_fuzz(NAME com_plan MAX_LEN 131072 LIBS com-plan_objects)
stride_add_fuzz(NAME wbc_step MAX_LEN 131072 LIBS wbc-step_objects)
stride_add_fuzz(NAME frames_report MAX_LEN 131072 LIBS frames_objects)
# Configuration files and scenarios (YAML), robot descriptions, PCD and PNG files.
stride_add_fuzz(NAME tool_config MAX_LEN 8192 DICT yaml.dict
  LIBS map-fuse_objects map-score_objects footholds_objects com-plan_objects wbc-step_objects)
stride_add_fuzz(NAME scenario MAX_LEN 8192 DICT yaml.dict)
stride_add_fuzz(NAME robot_model MAX_LEN 65536 DICT urdf.dict LIBS stride_tool)
# NO_TEST: PCL's PCDReader::read still has a heap use after free the header check does not
# keep out (tests/fuzz/open/pcd-use-after-free-in-pcl-read.pcd); the target finds it within a
# minute, so it is not a test until that is fixed.
stride_add_fuzz(NAME pcd MAX_LEN 16384 LIBS stride_pcd NO_TEST)
stride_add_fuzz(NAME png MAX_LEN 16384)

# The sanitize preset builds every tool too (the tests of tests/tools run them).
foreach(tool frames simulate map-fuse map-score footholds com-plan wbc-step)
  if(TARGET ${tool})
    set_property(GLOBAL APPEND PROPERTY STRIDE_SANITIZE_TARGETS ${tool})
  endif()
endforeach()
