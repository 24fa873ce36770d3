stride_add_gtest(NAME stride_test_motion SOURCES
  quintic_spline_test.cpp
  euler_zyx_test.cpp
  torso_control_test.cpp
  horizon_test.cpp
  motion_problem_test.cpp
  motion_planner_test.cpp)

# Per-tick allocations of MotionPlanner::plan, counted by a malloc interposed in its own binary.
stride_add_gtest(NAME stride_test_motion_alloc SOURCES no_malloc_test.cpp
  LIBS stride_test_allocation_counter)
