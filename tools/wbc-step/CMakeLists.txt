# wbc-step's own link line, on top of what tools/CMakeLists.txt gives every tool: the --config
# YAML.
target_link_libraries(wbc-step_objects PUBLIC yaml-cpp)
