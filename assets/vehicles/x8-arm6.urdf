<?xml version="1.0"?>
<!-- A coaxial X8 octocopter with a 6-joint arm (QMS's sizing); written by scripts/vehicles.py -->
<robot name="x8-arm6">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="2.4"/>
      <inertia ixx="0.019999999999999997" ixy="0.0" ixz="0.0" iyy="0.019999999999999997" iyz="0.0" izz="0.036"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><box size="0.3 0.3 0.1"/></geometry>
      <material name=""><color rgba="0.25 0.25 0.3 1.0"/></material>
    </visual>
  </link>
  <link name="rotor_0">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_0_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_0"/>
    <origin xyz="0.1767766952966369 0.17677669529663687 0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_0_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_0_joint</jointName>
      <linkName>rotor_0</linkName>
      <turningDirection>ccw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>0</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_1_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_1"/>
    <origin xyz="0.1767766952966369 0.17677669529663687 -0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_1_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_1_joint</jointName>
      <linkName>rotor_1</linkName>
      <turningDirection>cw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>1</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_2">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_2_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_2"/>
    <origin xyz="-0.17677669529663687 0.1767766952966369 0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_2_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_2_joint</jointName>
      <linkName>rotor_2</linkName>
      <turningDirection>cw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>2</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_3">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_3_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_3"/>
    <origin xyz="-0.17677669529663687 0.1767766952966369 -0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_3_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_3_joint</jointName>
      <linkName>rotor_3</linkName>
      <turningDirection>ccw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>3</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_4">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_4_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_4"/>
    <origin xyz="-0.17677669529663692 -0.17677669529663687 0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_4_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>ccw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>4</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_5">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_5_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_5"/>
    <origin xyz="-0.17677669529663692 -0.17677669529663687 -0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_5_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_5_joint</jointName>
      <linkName>rotor_5</linkName>
      <turningDirection>cw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>5</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_6">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_6_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_6"/>
    <origin xyz="0.17677669529663684 -0.17677669529663692 0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_6_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_6_joint</jointName>
      <linkName>rotor_6</linkName>
      <turningDirection>cw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>6</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_7">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.012"/>
      <inertia ixx="4.25e-05" ixy="0.0" ixz="0.0" iyy="4.25e-05" iyz="0.0" izz="8.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.16" length="0.005"/></geometry>
      <material name=""><color rgba="0.2 0.2 0.2 0.6"/></material>
    </visual>
  </link>
  <joint name="rotor_7_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_7"/>
    <origin xyz="0.17677669529663684 -0.17677669529663692 -0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_7_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_7_joint</jointName>
      <linkName>rotor_7</linkName>
      <turningDirection>ccw</turningDirection>
      <timeConstantUp>0.02</timeConstantUp>
      <timeConstantDown>0.04</timeConstantDown>
      <maxRotVelocity>900.0</maxRotVelocity>
      <motorConstant>1.6e-05</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>7</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="shoulder">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.15"/>
      <inertia ixx="4.5e-05" ixy="1.5e-06" ixz="0.0" iyy="0.000125" iyz="0.0" izz="0.000125"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name=""><color rgba="0.7 0.7 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder"/>
    <origin xyz="0.0 0.0 -0.06" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="2.0" velocity="3.0"/>
    <dynamics damping="0.002" friction="0.0"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.15"/>
      <inertia ixx="1.5e-05" ixy="1.5e-06" ixz="0.0" iyy="0.000125" iyz="0.0" izz="0.000125"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name=""><color rgba="0.7 0.6 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="j2" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0.0 0.0 -0.03" rpy="1.5707963267948966 0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="2.0" velocity="3.0"/>
    <dynamics damping="0.002" friction="0.0"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.12"/>
      <inertia ixx="1.2e-05" ixy="1.2000000000000002e-06" ixz="0.0" iyy="0.0001" iyz="0.0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name=""><color rgba="0.7 0.49999999999999994 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="j3" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.12 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit lower="-2.5" upper="2.5" effort="1.5" velocity="3.0"/>
    <dynamics damping="0.002" friction="0.0"/>
  </joint>
  <link name="wrist1">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.07"/>
      <inertia ixx="7.000000000000001e-06" ixy="7.000000000000001e-07" ixz="0.0" iyy="5.833333333333334e-05" iyz="0.0" izz="5.833333333333334e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name=""><color rgba="0.7 0.3999999999999999 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="j4" type="revolute">
    <parent link="forearm"/>
    <child link="wrist1"/>
    <origin xyz="0.11 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="0.5" velocity="3.0"/>
    <dynamics damping="0.002" friction="0.0"/>
  </joint>
  <link name="wrist2">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.06"/>
      <inertia ixx="6e-06" ixy="6.000000000000001e-07" ixz="0.0" iyy="5e-05" iyz="0.0" izz="5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name=""><color rgba="0.7 0.29999999999999993 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="j5" type="revolute">
    <parent link="wrist1"/>
    <child link="wrist2"/>
    <origin xyz="0.0 0.0 0.03" rpy="0.0 -1.5707963267948966 0.0"/>
    <axis xyz="0.0 0.6 0.8"/>
    <limit lower="-2.0" upper="2.0" effort="0.5" velocity="3.0"/>
    <dynamics damping="0.002" friction="0.0"/>
  </joint>
  <link name="wrist3">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.05"/>
      <inertia ixx="5e-06" ixy="5.000000000000001e-07" ixz="0.0" iyy="4.166666666666668e-05" iyz="0.0" izz="4.166666666666668e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name=""><color rgba="0.7 0.19999999999999996 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="j6" type="revolute">
    <parent link="wrist2"/>
    <child link="wrist3"/>
    <origin xyz="0.04 0.0 0.0" rpy="0.3 0.2 0.1"/>
    <axis xyz="1.0 0.0 0.0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="0.3" velocity="3.0"/>
    <dynamics damping="0.002" friction="0.0"/>
  </joint>
  <link name="gripper">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><sphere radius="0.012"/></geometry>
      <material name=""><color rgba="0.1 0.8 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="gripper_fixed" type="fixed">
    <parent link="wrist3"/>
    <child link="gripper"/>
    <origin xyz="0.06 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
