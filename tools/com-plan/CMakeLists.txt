# com-plan's own link line, on top of what tools/CMakeLists.txt gives every tool: the --config
# YAML.
target_link_libraries(com-plan_objects PUBLIC yaml-cpp)
