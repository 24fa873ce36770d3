# Unit tests of lib/robot. The Bullet references (forward dynamics, link poses, kinetic energy)
# use lib/sim's multibody builder and call Bullet directly, so Bullet is linked here.
stride_add_gtest(NAME stride_test_robot
  SOURCES urdf_loader_test.cpp collision_shapes_test.cpp configuration_test.cpp kinematics_test.cpp crba_test.cpp
          rnea_test.cpp forward_dynamics_test.cpp leg_inverse_kinematics_test.cpp
          stance_torques_test.cpp multibody_builder_test.cpp bullet_reference.cpp
          robot_parameters_test.cpp
  LIBS PkgConfig::BULLET)

# Its own binary: the allocation counter interposes malloc for the whole process.
stride_add_gtest(NAME stride_test_robot_no_malloc SOURCES no_allocation_test.cpp
  LIBS stride_test_allocation_counter)
