# map-score's own link line, on top of what tools/CMakeLists.txt gives every tool: the --config
# YAML.
target_link_libraries(map-score_objects PUBLIC yaml-cpp)
