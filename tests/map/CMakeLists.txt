# Unit tests of lib/map. PCL is linked directly: the tests write PCD files with it and compare
# our normals with its NormalEstimation (an independent implementation).
enable_language(C)  # see lib/map/CMakeLists.txt: PCL's io component finds VTK, which needs C
find_package(PCL 1.13 REQUIRED COMPONENTS common io features search kdtree)
# The self-filter's end-to-end test loads the example robot with lib/robot.
set(map_robot_tests)
if("robot" IN_LIST STRIDE_MODULES)
  set(map_robot_tests robot_self_filter_robot_test.cpp)
endif()
stride_add_gtest(NAME stride_test_map
  SOURCES cloud_filter_test.cpp elevation_fusion_test.cpp elevation_inpainting_test.cpp
          elevation_map_test.cpp map_processing_test.cpp map_render_test.cpp
          sensor_noise_model_test.cpp surface_normals_test.cpp robot_self_filter_test.cpp
          ${map_robot_tests}
  LIBS stride_pcd pcl_common pcl_io pcl_features pcl_search pcl_kdtree opencv_core opencv_imgproc
       opencv_photo opencv_imgcodecs)
# Its own binary: the allocation counter interposes malloc for the whole process.
stride_add_gtest(NAME stride_test_map_alloc SOURCES elevation_fusion_alloc_test.cpp
  LIBS stride_test_allocation_counter)
