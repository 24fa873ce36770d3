# map-fuse's own link line, on top of what tools/CMakeLists.txt gives every tool: PCD files
# (stride_pcd, PCL io, kept out of libstride) and the --config YAML.
target_link_libraries(map-fuse_objects PUBLIC stride_pcd yaml-cpp)
