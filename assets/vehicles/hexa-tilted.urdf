<?xml version="1.0"?>
<!-- A hexarotor with rotors tilted 20 degrees (Rajappa et al. 2015) on RotorS' Firefly; written by scripts/vehicles.py -->
<robot name="hexa-tilted">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0347563" ixy="0.0" ixz="0.0" iyy="0.0458929" iyz="0.0" izz="0.0806492"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.08" length="0.05"/></geometry>
      <material name=""><color rgba="0.5 0.3 0.2 1.0"/></material>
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
    <origin xyz="0.215 0.0 0.03" rpy="0.3490658503988659 0.0 0.0"/>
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
    <origin xyz="0.10750000000000003 0.1861954618136543 0.03" rpy="-0.3490658503988659 0.0 1.0471975511965976"/>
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
    <origin xyz="-0.10749999999999996 0.18619546181365432 0.03" rpy="0.3490658503988659 0.0 2.0943951023931953"/>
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
    <origin xyz="-0.215 2.6329906181668094e-17 0.03" rpy="-0.3490658503988659 0.0 3.141592653589793"/>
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
  <link name="rotor_4">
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
  <joint name="rotor_4_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_4"/>
    <origin xyz="-0.1075000000000001 -0.18619546181365423 0.03" rpy="0.3490658503988659 0.0 4.1887902047863905"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_4_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_4_joint</jointName>
      <linkName>rotor_4</linkName>
      <turningDirection>ccw</turningDirection>
      <timeConstantUp>0.0125</timeConstantUp>
      <timeConstantDown>0.025</timeConstantDown>
      <maxRotVelocity>838.0</maxRotVelocity>
      <motorConstant>8.54858e-06</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>4</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="rotor_5">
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
  <joint name="rotor_5_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rotor_5"/>
    <origin xyz="0.10750000000000003 -0.1861954618136543 0.03" rpy="-0.3490658503988659 0.0 5.235987755982989"/>
    <axis xyz="0.0 0.0 1.0"/>
  </joint>
  <gazebo>
    <plugin name="rotor_5_model" filename="librotors_gazebo_motor_model.so">
      <jointName>rotor_5_joint</jointName>
      <linkName>rotor_5</linkName>
      <turningDirection>cw</turningDirection>
      <timeConstantUp>0.0125</timeConstantUp>
      <timeConstantDown>0.025</timeConstantDown>
      <maxRotVelocity>838.0</maxRotVelocity>
      <motorConstant>8.54858e-06</motorConstant>
      <momentConstant>0.016</momentConstant>
      <motorNumber>5</motorNumber>
      <rotorDragCoefficient>8.06428e-05</rotorDragCoefficient>
      <rollingMomentCoefficient>1e-06</rollingMomentCoefficient>
    </plugin>
  </gazebo>
  <link name="upper">
    <inertial>
      <origin xyz="0.0 0.0 -0.05" rpy="0.0 0.0 0.0"/>
      <mass value="0.07"/>
      <inertia ixx="5.833333333333334e-05" ixy="0.0" ixz="0.0" iyy="5.833333333333334e-05" iyz="0.0" izz="0.0"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.05" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.006" length="0.1"/></geometry>
      <material name=""><color rgba="0.8 0.4 0.1 1.0"/></material>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper"/>
    <origin xyz="0.0 0.0 -0.04" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0.63" velocity="6.0"/>
  </joint>
  <link name="lower">
    <inertial>
      <origin xyz="0.0 0.0 -0.045" rpy="0.0 0.0 0.0"/>
      <mass value="0.09"/>
      <inertia ixx="6.074999999999999e-05" ixy="0.0" ixz="0.0" iyy="6.074999999999999e-05" iyz="0.0" izz="0.0"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.045" rpy="0.0 0.0 0.0"/>
      <geometry><cylinder radius="0.005" length="0.09"/></geometry>
      <material name=""><color rgba="0.1 0.4 0.8 1.0"/></material>
    </visual>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0.0 0.0 -0.1" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0.4" velocity="6.0"/>
  </joint>
  <link name="gripper">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name=""><color rgba="0.1 0.8 0.2 1.0"/></material>
    </visual>
  </link>
  <joint name="gripper_fixed" type="fixed">
    <parent link="lower"/>
    <child link="gripper"/>
    <origin xyz="0.0 0.0 -0.09" rpy="0.0 0.0 0.0"/>
  </joint>
</robot>
