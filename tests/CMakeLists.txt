# Unit tests mirror lib/ (tests/<module>/<file>_test.cpp, one GoogleTest binary per module),
# tool tests run the real binaries (tests/tools), benchmarks live in tests/bench.
find_package(GTest REQUIRED)
include(GoogleTest)

# Build time (issue 2, see the top-level CMakeLists.txt): test and benchmark binaries get line
# tables only (-g1) instead of full RelWithDebInfo -g, which halves the debug-info cost of their
# Eigen-heavy TUs (~35% of a test TU's compile time). Backtraces, sanitizer reports, perf and
# gdb's breakpoints and line stepping still work; gdb can't print locals in them (rebuild a test
# with -g for that). lib/ and tools/ keep full -g.
add_compile_options($<$<AND:$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>,$<CONFIG:RelWithDebInfo>>:-g1>)

# Unity builds of the test binaries: see the build-time note in the top-level CMakeLists.txt.

# No precompiled header for the tests: with GoogleTest + Eigen precompiled (which saved ~1.5 s
# per test TU), GCC 12 no longer treats std::string's inlined code as system-header code and
# 18 test TUs fail on its known false positive -Warray-bounds in char_traits::copy
# (operator+ on strings), which -Werror makes fatal.

# stride_add_gtest(NAME <name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>])
function(stride_add_gtest)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  if(STRIDE_UNITY)
    set_target_properties(${T_NAME} PROPERTIES UNITY_BUILD ON
      UNITY_BUILD_BATCH_SIZE ${STRIDE_UNITY_BATCH_SIZE})
  endif()
  target_link_libraries(${T_NAME} PRIVATE stride GTest::gtest GTest::gmock GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE
    STRIDE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" STRIDE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${T_NAME} DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    PROPERTIES TIMEOUT 600)
  # gtest_discover_tests flattens list-valued PROPERTIES, so the labels are set by a script
  # CTest runs after discovery (TEST_LIST defaults to <target>_TESTS).
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_labels.cmake)
  file(WRITE ${labels_file}
    "set_tests_properties(\${${T_NAME}_TESTS} PROPERTIES LABELS \"unit;${T_LABELS}\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  # The sanitize preset builds `sanitize-targets` (tests/io), which collects these.
  if("sanitize" IN_LIST T_LABELS)
    set_property(GLOBAL APPEND PROPERTY STRIDE_SANITIZE_TARGETS ${T_NAME})
  endif()
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  get_filename_component(name ${dir} NAME)
  if(name STREQUAL "bench")
    continue()
  endif()
  # tests/<module> only when that module is built; tests/tools only with the tools.
  # (lib/python is not a module of libstride: tests/python follows the Python reader.)
  if(NOT name STREQUAL "tools" AND NOT name STREQUAL "python" AND NOT name IN_LIST STRIDE_MODULES
     AND EXISTS ${CMAKE_SOURCE_DIR}/lib/${name})
    continue()
  endif()
  if(name STREQUAL "tools" AND NOT STRIDE_BUILD_TOOLS)
    continue()
  endif()
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${name})
  endif()
endforeach()

if(STRIDE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
