# no_allocation_test.cpp counts allocations with malloc interposed for this whole binary
# (tests/support); the other tests do not count, so they are unaffected.
stride_add_gtest(NAME stride_test_foothold
  SOURCES virtual_plane_test.cpp terrain_edge_test.cpp foothold_qp_test.cpp
          foothold_generator_test.cpp swing_trajectory_test.cpp foothold_planner_test.cpp
          no_allocation_test.cpp
  LIBS stride_test_allocation_counter)
