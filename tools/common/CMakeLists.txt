# stride_tool: the skeleton every tool's thin main.cpp links (option table on CLI11, common
# flags, exit codes, one-line diagnostics, the tick-protocol frame loop). Flag parsing and
# I/O, so it lives beside the tools and not in libstride.
add_library(stride_tool STATIC
  frame_loop.cpp
  inputs.cpp
  option_table.cpp
  robot_source.cpp
  robot_state_check.cpp
  tool.cpp)
if(STRIDE_UNITY)  # see the build-time note in the top-level CMakeLists.txt
  set_target_properties(stride_tool PROPERTIES UNITY_BUILD ON
    UNITY_BUILD_BATCH_SIZE ${STRIDE_UNITY_BATCH_SIZE})
endif()
target_include_directories(stride_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(stride_tool PUBLIC stride CLI11::CLI11)
# The headers every tool TU parses (CLI11, the skeleton, the FlatBuffers headers, Eigen,
# yaml-cpp: ~4 s of each TU's front end), precompiled once here; tools/CMakeLists.txt reuses
# this PCH for every tool (same flags; see the build-time note in the top-level CMakeLists.txt).
if(STRIDE_USE_PCH)
  target_precompile_headers(stride_tool PRIVATE
    <CLI/CLI.hpp> <Eigen/Dense> <yaml-cpp/yaml.h>
    ${CMAKE_CURRENT_SOURCE_DIR}/tool.hpp ${CMAKE_CURRENT_SOURCE_DIR}/robot_source.hpp
    <vector> <string> <map> <memory> <optional> <functional> <chrono> <algorithm> <cmath>)
endif()
