<?xml version="1.0"?>
<!-- A 50 kg-class quadruped written for stride from the published figures of ANYmal C
     (ANYbotics' data sheet and papers: about 50 kg, HAA joints at (+-0.30, +-0.104) m, a 0.06 m by
     0.084 m hip, 0.285 m thighs, 0.35 m shanks with the foot, 80 N m and 7.5 rad/s per joint);
     not a copy of any vendor file. 49.7 kg in total: base 30.5 kg with battery and sensors,
     4.8 kg per leg. HAA-HFE-KFE legs in the "X" configuration (front knees point backwards,
     hind knees forwards); spherical feet of radius 0.03 m. LF/RF/LH/RH naming. Inertias are
     those of each link's shapes; collision geometry uses primitives only.
     Sensor frames on fixed joints, as on the real robot: an IMU, a lidar on top, front and rear
     depth cameras (30 degrees down) and wide-angle cameras, left and right depth cameras (looking
     sideways and down); each *_camera link has x along the optical axis, y left, z up, and its
     *_optical child has z along the optical axis, x right, y down. The front depth camera's
     optical frame is the first optical link, the one simulate picks by default. -->
<robot name="heavy_quad">
  <!-- The root link carries no mass (as in many vendor files): the trunk is fixed to it. -->
  <link name="base"/>
  <joint name="base_to_trunk" type="fixed">
    <parent link="base"/>
    <child link="trunk"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="20.7"/>
      <inertia ixx="0.15525" ixy="0" ixz="0" iyy="0.63618" iyz="0" izz="0.67965"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.58 0.24 0.18"/></geometry>
    </collision>
  </link>
  <joint name="depth_camera_front_joint" type="fixed">
    <parent link="trunk"/>
    <child link="depth_camera_front"/>
    <origin xyz="0.34 0 0.03" rpy="0 0.523599 0"/>
  </joint>
  <link name="depth_camera_front">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.27083e-05" ixy="0" ixz="0" iyy="1.04167e-05" iyz="0" izz="7.27083e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.0125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.09 0.025"/></geometry>
    </collision>
  </link>
  <joint name="depth_camera_front_optical_joint" type="fixed">
    <parent link="depth_camera_front"/>
    <child link="depth_camera_front_optical"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="depth_camera_front_optical"/>
  <joint name="depth_camera_rear_joint" type="fixed">
    <parent link="trunk"/>
    <child link="depth_camera_rear"/>
    <origin xyz="-0.34 0 0.03" rpy="0 0.523599 3.14159"/>
  </joint>
  <link name="depth_camera_rear">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.27083e-05" ixy="0" ixz="0" iyy="1.04167e-05" iyz="0" izz="7.27083e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.0125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.09 0.025"/></geometry>
    </collision>
  </link>
  <joint name="depth_camera_rear_optical_joint" type="fixed">
    <parent link="depth_camera_rear"/>
    <child link="depth_camera_rear_optical"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="depth_camera_rear_optical"/>
  <joint name="depth_camera_left_joint" type="fixed">
    <parent link="trunk"/>
    <child link="depth_camera_left"/>
    <origin xyz="0 0.135 0.05" rpy="0 0.523599 1.5708"/>
  </joint>
  <link name="depth_camera_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.27083e-05" ixy="0" ixz="0" iyy="1.04167e-05" iyz="0" izz="7.27083e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.0125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.09 0.025"/></geometry>
    </collision>
  </link>
  <joint name="depth_camera_left_optical_joint" type="fixed">
    <parent link="depth_camera_left"/>
    <child link="depth_camera_left_optical"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="depth_camera_left_optical"/>
  <joint name="depth_camera_right_joint" type="fixed">
    <parent link="trunk"/>
    <child link="depth_camera_right"/>
    <origin xyz="0 -0.135 0.05" rpy="0 0.523599 -1.5708"/>
  </joint>
  <link name="depth_camera_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.27083e-05" ixy="0" ixz="0" iyy="1.04167e-05" iyz="0" izz="7.27083e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.0125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.09 0.025"/></geometry>
    </collision>
  </link>
  <joint name="depth_camera_right_optical_joint" type="fixed">
    <parent link="depth_camera_right"/>
    <child link="depth_camera_right_optical"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="depth_camera_right_optical"/>
  <joint name="wide_angle_camera_front_joint" type="fixed">
    <parent link="trunk"/>
    <child link="wide_angle_camera_front"/>
    <origin xyz="0.33 0 0.08" rpy="0 0.17 0"/>
  </joint>
  <link name="wide_angle_camera_front">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2.73333e-05" ixy="0" ixz="0" iyy="1.33333e-05" iyz="0" izz="1.93333e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="wide_angle_camera_front_optical_joint" type="fixed">
    <parent link="wide_angle_camera_front"/>
    <child link="wide_angle_camera_front_optical"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="wide_angle_camera_front_optical"/>
  <joint name="wide_angle_camera_rear_joint" type="fixed">
    <parent link="trunk"/>
    <child link="wide_angle_camera_rear"/>
    <origin xyz="-0.33 0 0.08" rpy="0 0.17 3.14159"/>
  </joint>
  <link name="wide_angle_camera_rear">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2.73333e-05" ixy="0" ixz="0" iyy="1.33333e-05" iyz="0" izz="1.93333e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.05 0.04"/></geometry>
    </collision>
  </link>
  <joint name="wide_angle_camera_rear_optical_joint" type="fixed">
    <parent link="wide_angle_camera_rear"/>
    <child link="wide_angle_camera_rear_optical"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <link name="wide_angle_camera_rear_optical"/>
  <joint name="face_front_joint" type="fixed">
    <parent link="trunk"/>
    <child link="face_front"/>
    <origin xyz="0.31 0 0.04" rpy="0 0 0"/>
  </joint>
  <link name="face_front">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00628" ixy="0" ixz="0" iyy="0.0016" iyz="0" izz="0.005"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.22 0.12"/></geometry>
    </collision>
  </link>
  <joint name="face_rear_joint" type="fixed">
    <parent link="trunk"/>
    <child link="face_rear"/>
    <origin xyz="-0.31 0 0.04" rpy="0 0 0"/>
  </joint>
  <link name="face_rear">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00628" ixy="0" ixz="0" iyy="0.0016" iyz="0" izz="0.005"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.22 0.12"/></geometry>
    </collision>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="trunk"/>
    <child link="imu_link"/>
    <origin xyz="0.05 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="imu_link"/>
  <joint name="lidar_joint" type="fixed">
    <parent link="trunk"/>
    <child link="lidar"/>
    <origin xyz="-0.2 0 0.16" rpy="0 0 0"/>
  </joint>
  <link name="lidar">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.83"/>
      <inertia ixx="0.00091964" ixy="0" ixz="0" iyy="0.00091964" iyz="0" izz="0.00112216"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.052" length="0.072"/></geometry>
    </collision>
  </link>
  <joint name="battery_joint" type="fixed">
    <parent link="trunk"/>
    <child link="battery"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="battery">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.5"/>
      <inertia ixx="0.0146667" ixy="0" ixz="0" iyy="0.0762667" iyz="0" izz="0.0850667"/>
    </inertial>
  </link>
  <joint name="handle_joint" type="fixed">
    <parent link="trunk"/>
    <child link="handle"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="handle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000216667" ixy="0" ixz="0" iyy="0.0039" iyz="0" izz="0.00381667"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.04 0.06"/></geometry>
    </collision>
  </link>

  <!-- LF leg -->
  <joint name="LF_HAA" type="revolute">
    <parent link="trunk"/>
    <child link="LF_HIP"/>
    <origin xyz="0.2999 0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
  </joint>
  <link name="LF_HIP">
    <inertial>
      <origin xyz="0.05 0.05 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00317917" ixy="0" ixz="0" iyy="0.003025" iyz="0" izz="0.00317917"/>
    </inertial>
    <collision>
      <origin xyz="0.0599 0.06 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0.0599 0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="80" velocity="7.5"/>
  </joint>
  <link name="LF_THIGH">
    <inertial>
      <origin xyz="0 0.07 -0.17" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.0155513" ixy="0" ixz="0" iyy="0.0160646" iyz="0" izz="0.00183333"/>
    </inertial>
    <collision>
      <origin xyz="0 0.06 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.05 0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.1003 -0.285" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="0.3" effort="80" velocity="7.5"/>
  </joint>
  <link name="LF_SHANK">
    <inertial>
      <origin xyz="0.0396 -0.0065 -0.1521" rpy="0 -0.254701 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00388245" ixy="0" ixz="0" iyy="0.00388245" iyz="0" izz="0.00012"/>
    </inertial>
    <collision>
      <origin xyz="0.04136 -0.013 -0.15886" rpy="0 -0.254701 0"/>
      <geometry><box size="0.04 0.04 0.319268"/></geometry>
    </collision>
  </link>
  <joint name="LF_SHANK_TO_FOOT" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0.088 -0.013 -0.338" rpy="0 0 0"/>
  </joint>
  <link name="LF_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.4e-05" ixy="0" ixz="0" iyy="5.4e-05" iyz="0" izz="5.4e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <!-- RF leg -->
  <joint name="RF_HAA" type="revolute">
    <parent link="trunk"/>
    <child link="RF_HIP"/>
    <origin xyz="0.2999 -0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
  </joint>
  <link name="RF_HIP">
    <inertial>
      <origin xyz="0.05 -0.05 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00317917" ixy="0" ixz="0" iyy="0.003025" iyz="0" izz="0.00317917"/>
    </inertial>
    <collision>
      <origin xyz="0.0599 -0.06 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0.0599 -0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="80" velocity="7.5"/>
  </joint>
  <link name="RF_THIGH">
    <inertial>
      <origin xyz="0 -0.07 -0.17" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.0155513" ixy="0" ixz="0" iyy="0.0160646" iyz="0" izz="0.00183333"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.06 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.05 0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.1003 -0.285" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 -0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="0.3" effort="80" velocity="7.5"/>
  </joint>
  <link name="RF_SHANK">
    <inertial>
      <origin xyz="0.0396 0.0065 -0.1521" rpy="0 -0.254701 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00388245" ixy="0" ixz="0" iyy="0.00388245" iyz="0" izz="0.00012"/>
    </inertial>
    <collision>
      <origin xyz="0.04136 0.013 -0.15886" rpy="0 -0.254701 0"/>
      <geometry><box size="0.04 0.04 0.319268"/></geometry>
    </collision>
  </link>
  <joint name="RF_SHANK_TO_FOOT" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0.088 0.013 -0.338" rpy="0 0 0"/>
  </joint>
  <link name="RF_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.4e-05" ixy="0" ixz="0" iyy="5.4e-05" iyz="0" izz="5.4e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <!-- LH leg -->
  <joint name="LH_HAA" type="revolute">
    <parent link="trunk"/>
    <child link="LH_HIP"/>
    <origin xyz="-0.2999 0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
  </joint>
  <link name="LH_HIP">
    <inertial>
      <origin xyz="-0.05 0.05 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00317917" ixy="0" ixz="0" iyy="0.003025" iyz="0" izz="0.00317917"/>
    </inertial>
    <collision>
      <origin xyz="-0.0599 0.06 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/>
    <child link="LH_THIGH"/>
    <origin xyz="-0.0599 0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="80" velocity="7.5"/>
  </joint>
  <link name="LH_THIGH">
    <inertial>
      <origin xyz="0 0.07 -0.17" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.0155513" ixy="0" ixz="0" iyy="0.0160646" iyz="0" izz="0.00183333"/>
    </inertial>
    <collision>
      <origin xyz="0 0.06 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.05 0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.1003 -0.285" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/>
    <child link="LH_SHANK"/>
    <origin xyz="0 0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="2.7" effort="80" velocity="7.5"/>
  </joint>
  <link name="LH_SHANK">
    <inertial>
      <origin xyz="-0.0396 -0.0065 -0.1521" rpy="0 0.254701 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00388245" ixy="0" ixz="0" iyy="0.00388245" iyz="0" izz="0.00012"/>
    </inertial>
    <collision>
      <origin xyz="-0.04136 -0.013 -0.15886" rpy="0 0.254701 0"/>
      <geometry><box size="0.04 0.04 0.319268"/></geometry>
    </collision>
  </link>
  <joint name="LH_SHANK_TO_FOOT" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_FOOT"/>
    <origin xyz="-0.088 -0.013 -0.338" rpy="0 0 0"/>
  </joint>
  <link name="LH_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.4e-05" ixy="0" ixz="0" iyy="5.4e-05" iyz="0" izz="5.4e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <!-- RH leg -->
  <joint name="RH_HAA" type="revolute">
    <parent link="trunk"/>
    <child link="RH_HIP"/>
    <origin xyz="-0.2999 -0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.72" effort="80" velocity="7.5"/>
  </joint>
  <link name="RH_HIP">
    <inertial>
      <origin xyz="-0.05 -0.05 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00317917" ixy="0" ixz="0" iyy="0.003025" iyz="0" izz="0.00317917"/>
    </inertial>
    <collision>
      <origin xyz="-0.0599 -0.06 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/>
    <child link="RH_THIGH"/>
    <origin xyz="-0.0599 -0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="80" velocity="7.5"/>
  </joint>
  <link name="RH_THIGH">
    <inertial>
      <origin xyz="0 -0.07 -0.17" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.0155513" ixy="0" ixz="0" iyy="0.0160646" iyz="0" izz="0.00183333"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.06 -0.12" rpy="0 0 0"/>
      <geometry><box size="0.07 0.05 0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.1003 -0.285" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/>
    <child link="RH_SHANK"/>
    <origin xyz="0 -0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="2.7" effort="80" velocity="7.5"/>
  </joint>
  <link name="RH_SHANK">
    <inertial>
      <origin xyz="-0.0396 0.0065 -0.1521" rpy="0 0.254701 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.00388245" ixy="0" ixz="0" iyy="0.00388245" iyz="0" izz="0.00012"/>
    </inertial>
    <collision>
      <origin xyz="-0.04136 0.013 -0.15886" rpy="0 0.254701 0"/>
      <geometry><box size="0.04 0.04 0.319268"/></geometry>
    </collision>
  </link>
  <joint name="RH_SHANK_TO_FOOT" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_FOOT"/>
    <origin xyz="-0.088 0.013 -0.338" rpy="0 0 0"/>
  </joint>
  <link name="RH_FOOT">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="5.4e-05" ixy="0" ixz="0" iyy="5.4e-05" iyz="0" izz="5.4e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
</robot>
