<?xml version="1.0"?>
<!-- A small quadrotor with no arm (RotorS' AscTec Hummingbird); written by scripts/vehicles.py -->
<robot name="quad-small">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.68"/>
      <inertia ixx="0.007" ixy="0.0" ixz="0.0" iyy="0.007" iyz="0.0" izz="0.012"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.1 0.1 0.03"/></geometry>
      <material name=""><color rgba="0.3 0.5 0.3 1.0"/></material>
    </visual>
  </link>
  <link name="rotor_0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.005"/>
      <inertia ixx="2.085205e-05" ixy="0.0" ixz="0.0" iyy="2.085205e-05" iyz="0.0" izz="4.17041e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.1" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_0_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_0"/>
    <origin xyz="0.17 0.0 0.01" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_0_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_0_joint</jointName>
      <linkName>rotor_0</linkName>
      <turningDirection>ccw</turningDirection>
      <timeConstantUp>0.0125</timeConstantUp>
      <timeConstantDown>0.025</timeConstantDown>
      <maxRotVelocity>838.0</maxRotVelocity>
      <motorConstant>8.54858e-06</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>0</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.005"/>
      <inertia ixx="2.085205e-05" ixy="0.0" ixz="0.0" iyy="2.085205e-05" iyz="0.0" izz="4.17041e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.1" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_1_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_1"/>
    <origin xyz="0.0 0.17 0.01" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_1_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <timeConstantUp>0.0125</timeConstantUp>
      <timeConstantDown>0.025</timeConstantDown>
      <maxRotVelocity>838.0</maxRotVelocity>
      <motorConstant>8.54858e-06</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>1</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_2">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.005"/>
      <inertia ixx="2.085205e-05" ixy="0.0" ixz="0.0" iyy="2.085205e-05" iyz="0.0" izz="4.17041e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.1" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_2_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_2"/>
    <origin xyz="-0.17 0.0 0.01" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_2_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>ccw</turningDirection>
      <timeConstantUp>0.0125</timeConstantUp>
      <timeConstantDown>0.025</timeConstantDown>
      <maxRotVelocity>838.0</maxRotVelocity>
      <motorConstant>8.54858e-06</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>2</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_3">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.005"/>
      <inertia ixx="2.085205e-05" ixy="0.0" ixz="0.0" iyy="2.085205e-05" iyz="0.0" izz="4.17041e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.1" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_3_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_3"/>
    <origin xyz="0.0 -0.17 0.01" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_3_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>cw</turningDirection>
      <timeConstantUp>0.0125</timeConstantUp>
      <timeConstantDown>0.025</timeConstantDown>
      <maxRotVelocity>838.0</maxRotVelocity>
      <motorConstant>8.54858e-06</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>3</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="gripper">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name=""><color rgba="0.1 0.8 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="gripper_fixed" type="fixed">
    <parent link="base_link"/>
    <child link="gripper"/>
    <origin xyz="0.0 0.0 -0.05" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
