# lib/robot: URDF robot model, kinematics and floating-base dynamics (README.md).
target_sources(stride PRIVATE
  composite_inertia.cpp
  configuration.cpp
  crba.cpp
  detail/urdf_document.cpp
  dynamics_workspace.cpp
  forward_dynamics.cpp
  kinematics.cpp
  leg_inverse_kinematics.cpp
  rnea.cpp
  robot_config.cpp
  robot_files.cpp
  robot_model.cpp
  robot_parameters.cpp
  stance_torques.cpp
  urdf_loader.cpp)
target_link_libraries(stride PRIVATE PkgConfig::URDFDOM yaml-cpp)
