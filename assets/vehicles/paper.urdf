<?xml version="1.0"?>
<!-- The paper's aerial manipulator: Khalifa and Fanni, Table 1; written by scripts/vehicles.py -->
<robot name="paper">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="1.0"/>
      <inertia ixx="0.013215" ixy="0.0" ixz="0.0" iyy="0.012522" iyz="0.0" izz="0.023527"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.12 0.12 0.04"/></geometry>
      <material name=""><color rgba="0.3 0.3 0.35 1.0"/></material>
    </visual>
  </link>
  <link name="link0">
    <inertial>
      <origin xyz="0.0 0.0 -0.015" rpy="0.0 0.0 0.0"/>
      <mass value="0.03"/>
      <inertia ixx="2.25e-06" ixy="0.0" ixz="0.0" iyy="2.25e-06" iyz="0.0" izz="0.0"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.015" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.006" length="0.03"/></geometry>
      <material name=""><color rgba="0.5 0.5 0.5 1.0"/></material>
    </visual>
  </link>
  <joint name="link0_fixed" type="fixed">
    <parent link="base_link"/>
    <child link="link0"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.035 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.055"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="2.2458333333333338e-05" iyz="0.0" izz="2.2458333333333338e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.006" length="0.07"/></geometry>
      <material name=""><color rgba="0.8 0.4 0.1 1.0"/></material>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="0.0 0.0 -0.03" rpy="-1.5707963267948966 0.0 -1.5707963267948966"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="0.0" upper="3.141592653589793" effort="0.63" velocity="10.0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.0425 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.112"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="6.743333333333335e-05" iyz="0.0" izz="6.743333333333335e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0425 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.005" length="0.085"/></geometry>
      <material name=""><color rgba="0.1 0.4 0.8 1.0"/></material>
    </visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.07 0.0 0.0" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0.4" velocity="10.0"/>
  </joint>
</robot>
