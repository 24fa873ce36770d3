# lib/io: frames, the binary and JSON Lines codecs, the reflection-driven checks.
target_sources(stride PRIVATE
  delta_frame.cpp
  eigen_view.cpp
  error.cpp
  field_path.cpp
  frame.cpp
  frame_builder.cpp
  frame_check.cpp
  json_parser.cpp
  json_syntax.cpp
  json_writer.cpp
  number_format.cpp
  reader.cpp
  schema.cpp
  utf8.cpp
  writer.cpp)
# Compressed records (formats/README.md, "Compressed files"); CRC-32 of delta frames (zlib).
find_package(ZLIB REQUIRED)
target_link_libraries(stride PRIVATE PkgConfig::ZSTD ZLIB::ZLIB)
