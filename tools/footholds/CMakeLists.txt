# footholds' own link lines, on top of what tools/CMakeLists.txt gives every tool: the --config
# YAML, and where the gait files are (installed, else the source tree's).
target_link_libraries(footholds_objects PUBLIC yaml-cpp)
target_compile_definitions(footholds_objects PRIVATE
  STRIDE_GAIT_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/stride/examples/gaits"
  STRIDE_GAIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}/examples/gaits")
