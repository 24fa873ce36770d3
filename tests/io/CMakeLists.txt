# lib/io unit tests. The codec tests also run in the sanitize preset (ASan + UBSan).

stride_add_gtest(NAME stride_test_io
  SOURCES
    codec_test.cpp
    compressed_stream_test.cpp
    delta_frame_test.cpp
    eigen_view_test.cpp
    field_path_test.cpp
    frame_builder_test.cpp
    frame_check_test.cpp
    json_syntax_test.cpp
    readme_examples_test.cpp
    reader_test.cpp
    sample_frames.cpp
  LABELS sanitize)
find_package(ZLIB REQUIRED)  # CRC-32 of delta frames, as the format says
target_link_libraries(stride_test_io PRIVATE PkgConfig::ZSTD ZLIB::ZLIB)

# --- sanitize preset ------------------------------------------------------------------------
# `sanitize-targets` builds everything the sanitize test preset runs (tests labelled
# "sanitize"). Targets register themselves in the global property STRIDE_SANITIZE_TARGETS; the
# dependencies are added once every directory has been processed.
add_custom_target(sanitize-targets)
function(stride_sanitize_target_dependencies)
  get_property(targets GLOBAL PROPERTY STRIDE_SANITIZE_TARGETS)
  foreach(t IN LISTS targets)
    if(TARGET ${t})
      add_dependencies(sanitize-targets ${t})
    endif()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL stride_sanitize_target_dependencies)

# --- libFuzzer target for the reader ----------------------------------------------------------
# lib/io is compiled into the fuzzer itself with -fsanitize=fuzzer, so libFuzzer sees coverage
# of the code under test (libstride is built without coverage instrumentation).
if(STRIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRIDE_FUZZ needs clang (libFuzzer); configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  file(GLOB io_sources ${CMAKE_SOURCE_DIR}/lib/io/*.cpp)
  add_executable(fuzz_reader fuzz_reader.cpp ${io_sources} ${STRIDE_SCHEMA_SOURCES})
  add_dependencies(fuzz_reader stride_schema)
  target_include_directories(fuzz_reader PRIVATE ${STRIDE_INCLUDE_DIR} ${STRIDE_GENERATED_DIR})
  target_link_libraries(fuzz_reader PRIVATE Eigen3::Eigen flatbuffers::flatbuffers_shared
                        PkgConfig::ZSTD ZLIB::ZLIB)
  target_compile_options(fuzz_reader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_reader PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY STRIDE_SANITIZE_TARGETS fuzz_reader)
  # New inputs go to the build tree; tests/io/corpus holds the committed seeds.
  set(fuzz_work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus)
  file(MAKE_DIRECTORY ${fuzz_work})
  add_test(NAME io.fuzz_reader
    COMMAND fuzz_reader -max_total_time=60 -rss_limit_mb=2048 -max_len=65536
            -print_final_stats=1 ${fuzz_work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(io.fuzz_reader PROPERTIES LABELS "sanitize;fuzz" TIMEOUT 300)
endif()
