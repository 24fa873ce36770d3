<?xml version="1.0"?>
<!-- An 8 kg-class quadruped written for stride from published figures of the MIT Mini
     Cheetah class (Katz, Di Carlo, Kim, ICRA 2019): 8.3 kg in total (body 3.3 kg, 1.26 kg per
     leg), ab/ad joints 0.38 m apart lengthwise and 0.098 m across, a 0.062 m ab/ad link, 0.209 m
     thighs and 0.195 m shanks, all knees pointing backwards (thigh positive = foot backwards, knee
     negative), 17 N m at ab/ad and hip, 26 N m at the knee, 40 rad/s (26 at the knee); spherical
     feet of radius 0.019 m on fixed joints. FL/FR/RL/RR naming. Inertias are those of the shapes
     each link is made of; collision geometry uses primitives only. Only an IMU frame: it has no
     camera link, so simulate mounts its depth sensor by the default rule (simulate(1)). -->
<robot name="light_quad">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.3"/>
      <inertia ixx="0.0053911" ixy="0" ixz="0" iyy="0.04246" iyz="0" izz="0.0423511"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.38 0.098 0.1"/></geometry>
    </collision>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="body"/>
    <child link="imu"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="imu"/>

  <!-- FL leg -->
  <joint name="FL_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="FL_hip"/>
    <origin xyz="0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="17" velocity="40"/>
  </joint>
  <link name="FL_hip">
    <inertial>
      <origin xyz="0 0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00038304" ixy="0" ixz="0" iyy="0.00062208" iyz="0" izz="0.00038304"/>
    </inertial>
    <collision>
      <origin xyz="0 0.04 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.048" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="3.5" effort="17" velocity="40"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0 0.016 -0.03" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00290398" ixy="0" ixz="0" iyy="0.00292596" iyz="0" izz="7.31213e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0.016 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.022 0.209"/></geometry>
    </collision>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_calf"/>
    <origin xyz="0 0.016 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.6" effort="26" velocity="26"/>
  </joint>
  <link name="FL_calf">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000174165" ixy="0" ixz="0" iyy="0.000174165" iyz="0" izz="2.73067e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.18"/></geometry>
    </collision>
  </link>
  <joint name="FL_foot_fixed" type="fixed">
    <parent link="FL_calf"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.888e-06" ixy="0" ixz="0" iyy="2.888e-06" iyz="0" izz="2.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>

  <!-- FR leg -->
  <joint name="FR_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="FR_hip"/>
    <origin xyz="0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="17" velocity="40"/>
  </joint>
  <link name="FR_hip">
    <inertial>
      <origin xyz="0 -0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00038304" ixy="0" ixz="0" iyy="0.00062208" iyz="0" izz="0.00038304"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.04 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.048" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="3.5" effort="17" velocity="40"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0 -0.016 -0.03" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00290398" ixy="0" ixz="0" iyy="0.00292596" iyz="0" izz="7.31213e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.016 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.022 0.209"/></geometry>
    </collision>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_calf"/>
    <origin xyz="0 -0.016 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.6" effort="26" velocity="26"/>
  </joint>
  <link name="FR_calf">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000174165" ixy="0" ixz="0" iyy="0.000174165" iyz="0" izz="2.73067e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.18"/></geometry>
    </collision>
  </link>
  <joint name="FR_foot_fixed" type="fixed">
    <parent link="FR_calf"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.888e-06" ixy="0" ixz="0" iyy="2.888e-06" iyz="0" izz="2.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>

  <!-- RL leg -->
  <joint name="RL_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="RL_hip"/>
    <origin xyz="-0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="17" velocity="40"/>
  </joint>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0 0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00038304" ixy="0" ixz="0" iyy="0.00062208" iyz="0" izz="0.00038304"/>
    </inertial>
    <collision>
      <origin xyz="0 0.04 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.048" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <parent link="RL_hip"/>
    <child link="RL_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="3.5" effort="17" velocity="40"/>
  </joint>
  <link name="RL_thigh">
    <inertial>
      <origin xyz="0 0.016 -0.03" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00290398" ixy="0" ixz="0" iyy="0.00292596" iyz="0" izz="7.31213e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0.016 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.022 0.209"/></geometry>
    </collision>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <parent link="RL_thigh"/>
    <child link="RL_calf"/>
    <origin xyz="0 0.016 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.6" effort="26" velocity="26"/>
  </joint>
  <link name="RL_calf">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000174165" ixy="0" ixz="0" iyy="0.000174165" iyz="0" izz="2.73067e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.18"/></geometry>
    </collision>
  </link>
  <joint name="RL_foot_fixed" type="fixed">
    <parent link="RL_calf"/>
    <child link="RL_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="RL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.888e-06" ixy="0" ixz="0" iyy="2.888e-06" iyz="0" izz="2.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>

  <!-- RR leg -->
  <joint name="RR_hip_joint" type="revolute">
    <parent link="body"/>
    <child link="RR_hip"/>
    <origin xyz="-0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="17" velocity="40"/>
  </joint>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0 -0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="0.00038304" ixy="0" ixz="0" iyy="0.00062208" iyz="0" izz="0.00038304"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.04 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.048" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="3.5" effort="17" velocity="40"/>
  </joint>
  <link name="RR_thigh">
    <inertial>
      <origin xyz="0 -0.016 -0.03" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="0.00290398" ixy="0" ixz="0" iyy="0.00292596" iyz="0" izz="7.31213e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.016 -0.1045" rpy="0 0 0"/>
      <geometry><box size="0.03 0.022 0.209"/></geometry>
    </collision>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <parent link="RR_thigh"/>
    <child link="RR_calf"/>
    <origin xyz="0 -0.016 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.6" effort="26" velocity="26"/>
  </joint>
  <link name="RR_calf">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="0.000174165" ixy="0" ixz="0" iyy="0.000174165" iyz="0" izz="2.73067e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.18"/></geometry>
    </collision>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="RR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.888e-06" ixy="0" ixz="0" iyy="2.888e-06" iyz="0" izz="2.888e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.019"/></geometry>
    </collision>
  </link>
</robot>
