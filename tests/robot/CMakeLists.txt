# Unit tests of lib/robot. The Bullet references (forward dynamics, link poses, kinetic energy)
# use lib/sim's multibody builder and call Bullet directly, so Bullet is linked here.
stride_add_gtest(NAME stride_test_robot
  SOURCES urdf_loader_test.cpp collision_shapes_test.cpp configuration_test.cpp kinematics_test.cpp crba_test.cpp
          rnea_test.cpp forward_dynamics_test.cpp leg_inverse_kinematics_test.cpp
          stance_torques_test.cpp multibody_builder_test.cpp bullet_reference.cpp
  LIBS PkgConfig::BULLET)

# The malloc-guard test compiles lib/robot's per-tick sources into its own binary with
# EIGEN_RUNTIME_NO_MALLOC and assertions on (RelWithDebInfo defines NDEBUG, which silences the
# guard): the guard only sees allocations in code compiled with it, and libstride is compiled
# without. Model loading (urdfdom, yaml-cpp) still comes from libstride; it runs before the guard.
set(robot_per_tick_sources configuration.cpp crba.cpp dynamics_workspace.cpp forward_dynamics.cpp
    kinematics.cpp leg_inverse_kinematics.cpp rnea.cpp robot_model.cpp stance_torques.cpp)
list(TRANSFORM robot_per_tick_sources PREPEND ${CMAKE_SOURCE_DIR}/lib/robot/)
stride_add_gtest(NAME stride_test_robot_no_malloc
  SOURCES no_allocation_test.cpp ${robot_per_tick_sources})
target_compile_definitions(stride_test_robot_no_malloc PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(stride_test_robot_no_malloc PRIVATE -UNDEBUG)
