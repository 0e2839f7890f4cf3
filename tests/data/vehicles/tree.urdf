<?xml version="1.0"?>
<!-- scripts/pinocchio_reference.py -->
<robot name="tree">
  <link name="base_link">
    <inertial><origin xyz="0.003 -0.002 0.01" rpy="-0.3944927962881577 -0.9954776460469568 0.8128454485036167"/><mass value="1.4"/><inertia ixx="0.0009758861808717369" ixy="8.542556033924743e-06" ixz="1.8731654484289397e-05" iyy="0.001122677584236476" iyz="-3.5334836291190796e-05" izz="0.00108335683550224"/></inertial>
  </link>
  <link name="rotor0">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="5.534802369148193e-06" ixy="0.0" ixz="0.0" iyy="2.477955128657147e-06" iyz="0.0" izz="5.5898051377163465e-06"/></inertial>
  </link>
  <joint name="rotor0_joint" type="continuous"><parent link="base_link"/><child link="rotor0"/><origin xyz="0.22 0.0 -0.01424129549164722" rpy="0.2617993877991494 0.05684916783929139 0.0"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor0_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor0_joint</jointName><linkName>rotor0</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>781.9122263389997</maxRotVelocity><motorConstant>8.867634301405696e-06</motorConstant><momentConstant>0.0190419678049516</momentConstant><motorNumber>0</motorNumber></plugin></gazebo>
  <link name="rotor1">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="5.4998536182952585e-06" ixy="0.0" ixz="0.0" iyy="3.5950746204691694e-06" iyz="0.0" izz="4.543587445573123e-06"/></inertial>
  </link>
  <joint name="rotor1_joint" type="continuous"><parent link="base_link"/><child link="rotor1"/><origin xyz="0.11000000000000003 0.1905255888325765 0.031952365218439596" rpy="-0.2617993877991494 -0.0705869412002999 1.0471975511965976"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor1_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor1_joint</jointName><linkName>rotor1</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>825.5200250359991</maxRotVelocity><motorConstant>7.381517976434101e-06</motorConstant><momentConstant>0.024763618679007112</momentConstant><motorNumber>1</motorNumber></plugin></gazebo>
  <link name="rotor2">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="2.0085426157591495e-06" ixy="0.0" ixz="0.0" iyy="7.77189739015222e-06" iyz="0.0" izz="7.518367606211503e-06"/></inertial>
  </link>
  <joint name="rotor2_joint" type="continuous"><parent link="base_link"/><child link="rotor2"/><origin xyz="-0.10999999999999995 0.1905255888325765 -0.014388165563295972" rpy="0.2617993877991494 0.04485876755473317 2.0943951023931953"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor2_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor2_joint</jointName><linkName>rotor2</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>835.0698008272402</maxRotVelocity><motorConstant>6.723389893128681e-06</motorConstant><momentConstant>0.02299309299025028</momentConstant><motorNumber>2</motorNumber></plugin></gazebo>
  <link name="rotor3">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="2.1970662677080304e-06" ixy="0.0" ixz="0.0" iyy="2.0283225480274347e-06" iyz="0.0" izz="1.634748169768698e-06"/></inertial>
  </link>
  <joint name="rotor3_joint" type="continuous"><parent link="base_link"/><child link="rotor3"/><origin xyz="-0.22 2.694222958124177e-17 0.008787482574120244" rpy="-0.2617993877991494 0.010687761009146618 3.141592653589793"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor3_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor3_joint</jointName><linkName>rotor3</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>911.3123707564747</maxRotVelocity><motorConstant>1.1695546057455193e-05</motorConstant><momentConstant>0.029864475073259532</momentConstant><motorNumber>3</motorNumber></plugin></gazebo>
  <link name="rotor4">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="4.938915021686286e-06" ixy="0.0" ixz="0.0" iyy="9.554272840223202e-06" iyz="0.0" izz="9.065606366837847e-06"/></inertial>
  </link>
  <joint name="rotor4_joint" type="continuous"><parent link="base_link"/><child link="rotor4"/><origin xyz="-0.1100000000000001 -0.19052558883257645 0.03959530573453404" rpy="0.2617993877991494 0.07248455647997817 4.1887902047863905"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor4_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor4_joint</jointName><linkName>rotor4</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>985.5063410074242</maxRotVelocity><motorConstant>7.484226939403554e-06</motorConstant><momentConstant>0.01954054456840635</momentConstant><motorNumber>4</motorNumber></plugin></gazebo>
  <link name="rotor5">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="9.468170736444173e-06" ixy="0.0" ixz="0.0" iyy="3.1942492498909555e-06" iyz="0.0" izz="9.189751622496087e-06"/></inertial>
  </link>
  <joint name="rotor5_joint" type="continuous"><parent link="base_link"/><child link="rotor5"/><origin xyz="0.11000000000000003 -0.1905255888325765 0.007878831891178377" rpy="-0.2617993877991494 0.07235162098206407 5.235987755982989"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor5_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor5_joint</jointName><linkName>rotor5</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>819.3591789033406</maxRotVelocity><motorConstant>6.188018044441577e-06</motorConstant><momentConstant>0.019222310881513292</momentConstant><motorNumber>5</motorNumber></plugin></gazebo>
  <link name="a1">
    <inertial><origin xyz="0.01 0.0 -0.02" rpy="0.37274728616869757 -0.8833566711063621 -0.659990876185925"/><mass value="0.08"/><inertia ixx="5.837561803685599e-05" ixy="1.1821969421571017e-05" ixz="2.6678964989991246e-06" iyy="5.491955274359061e-05" iyz="-5.722968764749921e-06" izz="4.681424648570596e-05"/></inertial>
  </link>
  <joint name="a1_j" type="revolute"><parent link="base_link"/><child link="a1"/><origin xyz="0.01 0.0 -0.05" rpy="0.3 -0.2 0.5"/><axis xyz="0.4588181757244356 -1.0475869785558498 -0.32116644489571083"/><limit lower="-2.0" upper="2.0" effort="1.0" velocity="5.0"/></joint>
  <link name="a1_frame">
  </link>
  <joint name="a1_fixed" type="fixed"><parent link="a1"/><child link="a1_frame"/><origin xyz="0.0 0.02 -0.04" rpy="0.1 0.2 -0.3"/></joint>
  <link name="a2">
    <inertial><origin xyz="0.0 0.01 -0.03" rpy="-0.6241652756939597 -0.990028778939684 0.6618197150280805"/><mass value="0.06"/><inertia ixx="5.513856554642376e-05" ixy="-1.0096588639810037e-06" ixz="-9.06359937819212e-06" iyy="5.4658346749477754e-05" iyz="6.3481945474134066e-06" izz="4.40249977068791e-05"/></inertial>
  </link>
  <joint name="a2_j" type="prismatic"><parent link="a1_frame"/><child link="a2"/><origin xyz="0.0 0.0 -0.01" rpy="0.0 0.4 0.0"/><axis xyz="0.0 0.0 -1.0"/><limit lower="0.0" upper="0.1" effort="10.0" velocity="5.0"/></joint>
  <link name="a3">
    <inertial><origin xyz="0.02 0.0 -0.01" rpy="0.025801359435442484 0.27666208791271796 -0.8876900131260013"/><mass value="0.05"/><inertia ixx="1.9651389146742962e-05" ixy="-4.734948708684704e-06" ixz="5.898567102624482e-06" iyy="2.3423240767014343e-05" iyz="3.828359723408011e-06" izz="2.3681588365277955e-05"/></inertial>
  </link>
  <joint name="a3_j" type="continuous"><parent link="a2"/><child link="a3"/><origin xyz="0.0 0.0 -0.06" rpy="-0.5 0.0 0.2"/><axis xyz="-0.0 -1.0 -0.0"/></joint>
  <link name="gripper">
  </link>
  <joint name="gripper_fixed" type="fixed"><parent link="a3"/><child link="gripper"/><origin xyz="0.05 0.0 0.0" rpy="0.0 0.0 0.0"/></joint>
  <link name="c1">
    <inertial><origin xyz="0.02 0.0 0.0" rpy="-0.031247513387544945 0.7768005885196303 -0.8098192401136599"/><mass value="0.04"/><inertia ixx="1.8991153651025654e-05" ixy="1.9634028851376758e-06" ixz="-3.9548056566810035e-06" iyy="1.3991647512586693e-05" iyz="-4.316097118133709e-06" izz="1.4883731815803613e-05"/></inertial>
  </link>
  <joint name="c1_j" type="revolute"><parent link="base_link"/><child link="c1"/><origin xyz="0.1 0.0 -0.02" rpy="0.0 0.0 0.7"/><axis xyz="-0.6679521928533565 0.08259399968297387 -0.4056123951963864"/><limit lower="-1.5" upper="1.5" effort="0.5" velocity="5.0"/></joint>
  <link name="c2">
    <inertial><origin xyz="0.01 0.0 -0.01" rpy="-0.03871915041320584 -0.4523797824648179 0.5297330244709295"/><mass value="0.03"/><inertia ixx="1.6700049108088062e-05" ixy="5.032964885127508e-06" ixz="5.272869525672675e-06" iyy="1.56235408107831e-05" iyz="-6.687162325728718e-06" izz="2.3375580792584947e-05"/></inertial>
  </link>
  <joint name="c2_j" type="revolute"><parent link="c1"/><child link="c2"/><origin xyz="0.04 0.0 0.0" rpy="1.0 0.0 0.0"/><axis xyz="1.1629804023141705 0.8955190846826271 -1.2869536885307675"/><limit lower="-1.5" upper="1.5" effort="0.5" velocity="5.0"/></joint>
</robot>
