# frames' own link line, on top of what tools/CMakeLists.txt gives every tool: `report
# --scenario` reads a scenario YAML.
target_link_libraries(frames_objects PUBLIC yaml-cpp)
