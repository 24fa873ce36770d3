# Benchmarks of lib/map (never run by ctest). PCL is linked directly for the reference
# pcl::NormalEstimation measured in the same binary.
enable_language(C)  # see lib/map/CMakeLists.txt: PCL's io component finds VTK, which needs C
find_package(PCL 1.13 REQUIRED COMPONENTS common features search kdtree)
# The self-filter's benchmark runs on the example robot through lib/robot.
set(map_robot_benches)
if("robot" IN_LIST STRIDE_MODULES)
  set(map_robot_benches bench_robot_self_filter.cpp)
endif()
stride_add_benchmark(NAME bench_map
  SOURCES bench_elevation_fusion.cpp bench_map_processing.cpp ${map_robot_benches}
  LIBS pcl_common pcl_features pcl_search pcl_kdtree)
