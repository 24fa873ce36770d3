# lib/io unit tests. The codec tests also run in the sanitize preset (ASan + UBSan); the
# libFuzzer target of the reader is tests/fuzz/reader.cpp.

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
