cmake_minimum_required(VERSION 3.25)
project(stride VERSION 0.1.0 DESCRIPTION "Composable Unix filters for perceptive quadruped locomotion"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(STRIDE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(STRIDE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(STRIDE_BUILD_TESTS "Build the unit and tool tests" ON)
option(STRIDE_BUILD_BENCH "Build the benchmarks in tests/bench" ON)
option(STRIDE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(STRIDE_BUILD_TOOLS "Build the tools in tools/" ON)
# The lib/ modules built into libstride, in dependency order. A developer working on one stage
# may configure a subset (-DSTRIDE_MODULES="common;qp" -DSTRIDE_BUILD_TOOLS=OFF); tests/<module>
# and tests/bench/<module> follow the same list.
set(STRIDE_MODULES "common;io;robot;qp;map;gait;foothold;motion;wbc;sim;report;viz" CACHE STRING
    "lib/ modules to build")

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_compile_options(-Wall -Wextra)
if(STRIDE_WERROR)
  add_compile_options(-Werror)
endif()
if(STRIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STRIDE_FUZZ)
  # libFuzzer's coverage instrumentation in every object, so the fuzz targets (tests/fuzz) are
  # guided by the code under test in libstride and the tools, not only by their own file. Only
  # the fuzz targets link libFuzzer itself (-fsanitize=fuzzer, with its main()); every other
  # binary keeps its own main, and the sanitizer runtime answers its coverage callbacks.
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()

# Build time (issue 2: a clean build on 2 cores under 10 minutes). Most of a TU's time here is
# Eigen's template instantiation and its debug info, so:
#  * lib/ and tools/ keep full RelWithDebInfo -g, but without GCC's variable-tracking
#    assignments pass (-fno-var-tracking-assignments: 5-17% of the compile time of an Eigen-heavy
#    TU). The trade-off: in optimized code gdb shows fewer variables' values (more "optimized
#    out", locations less precise); backtraces, line stepping, types and breakpoints are unchanged.
#  * tests/ and tests/bench get line tables only (-g1, see tests/CMakeLists.txt).
#  * unity builds (CMake's UNITY_BUILD) for the test binaries and the tools: a target's sources
#    compile in batches, #included into one generated TU, so GoogleTest, Eigen, CLI11 and the lib
#    headers are parsed, and their shared templates instantiated and optimized, once per batch
#    instead of once per file (the tests' CPU time halved: 634 s -> 314 s). The price: a change
#    to one file recompiles its batch, and file-local names (anonymous namespaces, statics) must
#    not repeat within a target. -DSTRIDE_UNITY=OFF for a tight edit-compile loop on one file.
#    Not libstride: it is what developers edit most, and its TUs already share a PCH.
#  * precompiled headers (GCC only: the sanitize and fuzz builds use clang) for the headers every
#    TU of a target parses: Eigen for libstride (lib/CMakeLists.txt); CLI11, the tool skeleton,
#    the FlatBuffers headers, Eigen and yaml-cpp for tools/ (tools/common/CMakeLists.txt). Not
#    for the tests (see tests/CMakeLists.txt).
add_compile_options(
  $<$<AND:$<COMPILE_LANG_AND_ID:CXX,GNU>,$<CONFIG:RelWithDebInfo>>:-fno-var-tracking-assignments>)
option(STRIDE_UNITY "Unity builds for the test binaries and the tools" ON)
set(STRIDE_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity batch")
option(STRIDE_PCH "Precompiled headers for libstride and the tools (GCC)" ON)
set(STRIDE_USE_PCH OFF)
if(STRIDE_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT STRIDE_SANITIZE AND NOT STRIDE_FUZZ)
  set(STRIDE_USE_PCH ON)
endif()

# --- dependencies: Debian 12 packages, installed by ./install-deps.sh -------------------------
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(FlatBuffers REQUIRED)
find_program(FLATC flatc REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(NLopt REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # compressed records (lib/io)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)    # heightmap images (lib/sim)
# Bullet's float64 build: its pkg-config file carries -DBT_USE_DOUBLE_PRECISION.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs photo)
# PCL is found by the module that uses it (lib/map), so its slow configure and its headers stay
# out of everything else.

# Public headers are included as <stride/module/file.hpp>; the build tree sees lib/ through a
# link named stride, the install tree gets a real include/stride folder.
set(STRIDE_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${STRIDE_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/lib ${STRIDE_INCLUDE_DIR}/stride SYMBOLIC)
set(STRIDE_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)

add_subdirectory(formats)
add_subdirectory(lib)
add_subdirectory(lib/python)
if(STRIDE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
add_subdirectory(man)
if(STRIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(examples)

# --- install: binaries, man pages, schema, libstride and its CMake package --------------------
include(CMakePackageConfigHelpers)
configure_package_config_file(lib/strideConfig.cmake.in
  ${CMAKE_BINARY_DIR}/strideConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/strideConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/strideConfig.cmake ${CMAKE_BINARY_DIR}/strideConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
install(EXPORT strideTargets NAMESPACE stride:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
