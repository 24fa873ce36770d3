# lib/viz: what the viewers of a record need (README.md): the scene computed from the frames
# (link poses through lib/robot, sampled trajectories, the planned ZMP), the MCAP writer and the
# Foxglove channels of `frames mcap`, the page of `frames view` (its script and style embedded
# from view/ at build time).
set(assets ${STRIDE_GENERATED_DIR}/stride/viz/view_assets.cpp)
set(asset_files ${CMAKE_CURRENT_SOURCE_DIR}/view/page.js ${CMAKE_CURRENT_SOURCE_DIR}/view/page.css)
add_custom_command(
  OUTPUT ${assets}
  COMMAND ${CMAKE_COMMAND} -DOUT=${assets} -DNAMES=kViewJs,kViewCss
          -DFILES=${CMAKE_CURRENT_SOURCE_DIR}/view/page.js,${CMAKE_CURRENT_SOURCE_DIR}/view/page.css
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "embedding the frames view page"
  VERBATIM)
# The rule lives with a target of this folder (a custom command only runs for targets of its own
# folder); libstride, defined in lib/, waits for it.
add_custom_target(stride_view_assets DEPENDS ${assets})
add_dependencies(stride stride_view_assets)
target_sources(stride PRIVATE foxglove.cpp foxglove_schemas.cpp mcap_writer.cpp record_view.cpp
                              scene.cpp ${assets})
find_package(ZLIB REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
target_link_libraries(stride PRIVATE ZLIB::ZLIB PkgConfig::ZSTD PkgConfig::LZ4)
