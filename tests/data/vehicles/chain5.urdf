<?xml version="1.0"?>
<!-- scripts/pinocchio_reference.py -->
<robot name="chain5">
  <link name="base_link">
    <inertial><origin xyz="0.0 0.0 0.005" rpy="0.6545553343001513 0.40461816617265445 0.34917732018860725"/><mass value="1.8"/><inertia ixx="0.0011418313076921494" ixy="0.0001499054532408269" ixz="-0.00011260292856032252" iyy="0.001021913183277089" iyz="4.7969694930594875e-05" izz="0.0006256556765770107"/></inertial>
  </link>
  <link name="rotor0">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="3.173709462831917e-06" ixy="0.0" ixz="0.0" iyy="4.387590515076994e-06" iyz="0.0" izz="2.600651774801899e-06"/></inertial>
  </link>
  <joint name="rotor0_joint" type="continuous"><parent link="base_link"/><child link="rotor0"/><origin xyz="0.25 0.0 0.0005453489759566534" rpy="0.0 0.04311894180097425 0.0"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor0_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor0_joint</jointName><linkName>rotor0</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>924.2750488752501</maxRotVelocity><motorConstant>7.1049243954685405e-06</motorConstant><momentConstant>0.020335481952545198</momentConstant><motorNumber>0</motorNumber></plugin></gazebo>
  <link name="rotor1">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="2.033273911360103e-06" ixy="0.0" ixz="0.0" iyy="6.02672399032469e-06" iyz="0.0" izz="6.199516021261205e-06"/></inertial>
  </link>
  <joint name="rotor1_joint" type="continuous"><parent link="base_link"/><child link="rotor1"/><origin xyz="0.12500000000000003 0.21650635094610965 0.031914185106545395" rpy="-0.0 -0.004818514767170393 1.0471975511965976"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor1_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor1_joint</jointName><linkName>rotor1</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>952.2779096968542</maxRotVelocity><motorConstant>8.28638669959939e-06</motorConstant><momentConstant>0.02503870635330461</momentConstant><motorNumber>1</motorNumber></plugin></gazebo>
  <link name="rotor2">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="9.641882677596233e-06" ixy="0.0" ixz="0.0" iyy="3.135150039618115e-06" iyz="0.0" izz="1.0764383507438758e-05"/></inertial>
  </link>
  <joint name="rotor2_joint" type="continuous"><parent link="base_link"/><child link="rotor2"/><origin xyz="-0.12499999999999994 0.21650635094610968 0.026597524972223844" rpy="0.0 0.028440635505172035 2.0943951023931953"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor2_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor2_joint</jointName><linkName>rotor2</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>810.1332338139323</maxRotVelocity><motorConstant>9.263801810302609e-06</motorConstant><momentConstant>0.011456343669045172</momentConstant><motorNumber>2</motorNumber></plugin></gazebo>
  <link name="rotor3">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="5.890205613715418e-06" ixy="0.0" ixz="0.0" iyy="8.3914626364191e-06" iyz="0.0" izz="1.291304469841143e-05"/></inertial>
  </link>
  <joint name="rotor3_joint" type="continuous"><parent link="base_link"/><child link="rotor3"/><origin xyz="-0.25 3.061616997868383e-17 0.0024578806961910657" rpy="-0.0 -0.038397310274624036 3.141592653589793"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor3_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor3_joint</jointName><linkName>rotor3</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>872.0385593674869</maxRotVelocity><motorConstant>1.11118913311751e-05</motorConstant><momentConstant>0.023997371559178172</momentConstant><motorNumber>3</motorNumber></plugin></gazebo>
  <link name="rotor4">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="6.9074567147527555e-06" ixy="0.0" ixz="0.0" iyy="8.063042696538603e-06" iyz="0.0" izz="1.7321117469738314e-06"/></inertial>
  </link>
  <joint name="rotor4_joint" type="continuous"><parent link="base_link"/><child link="rotor4"/><origin xyz="-0.1250000000000001 -0.2165063509461096 0.03855908180763225" rpy="0.0 0.057090350365755244 4.1887902047863905"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor4_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor4_joint</jointName><linkName>rotor4</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>900.3793240432997</maxRotVelocity><motorConstant>9.682281587478219e-06</motorConstant><momentConstant>0.016005963628926215</momentConstant><motorNumber>4</motorNumber></plugin></gazebo>
  <link name="rotor5">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="4.1121964442617675e-06" ixy="0.0" ixz="0.0" iyy="2.206243206087997e-06" iyz="0.0" izz="6.306360206245809e-06"/></inertial>
  </link>
  <joint name="rotor5_joint" type="continuous"><parent link="base_link"/><child link="rotor5"/><origin xyz="0.12500000000000003 -0.21650635094610965 -0.002407839498297138" rpy="-0.0 -0.0067679501607299936 5.235987755982989"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor5_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor5_joint</jointName><linkName>rotor5</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>926.3023692870885</maxRotVelocity><motorConstant>8.048282209915398e-06</motorConstant><momentConstant>0.01627188681162172</momentConstant><motorNumber>5</motorNumber></plugin></gazebo>
  <link name="l1">
    <inertial><origin xyz="-0.023860287329915145 -0.015879125908980996 -0.011996125129422993" rpy="-0.6684559725367165 0.13596735597784448 -0.18626763395981794"/><mass value="0.11155195925240602"/><inertia ixx="5.63017735542077e-05" ixy="1.0671729289460617e-05" ixz="2.1427348596693212e-05" iyy="0.00010106835903086757" iyz="-5.249714475384782e-06" izz="9.50910780782383e-05"/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><origin xyz="0.0 0.0 -0.05" rpy="-0.48630151876401273 -0.7048193752561112 1.1719338153437215"/><axis xyz="-0.7300273459102452 -0.015309499162755917 0.028083476811809623"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l2">
    <inertial><origin xyz="0.020281576189026873 -0.02999046606762394 -0.010994481106599632" rpy="-0.9589032103002648 -0.1403843564138123 -0.9915430299311492"/><mass value="0.07705360610666809"/><inertia ixx="4.0560539235621776e-05" ixy="-1.548615623019679e-05" ixz="-1.423407247629554e-06" iyy="8.030615007976692e-05" iyz="1.4637660007150152e-05" izz="7.109049962557984e-05"/></inertial>
  </link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.0755912257932677 0.06649503369198718 0.003396548074163272" rpy="0.529843063328868 1.3807052533074589 -0.9010658512559812"/><axis xyz="1.244734119051597 0.5332526507890211 1.131178797777373"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l3">
    <inertial><origin xyz="-0.020960087958686716 -0.010003032390578908 0.0037246181131641992" rpy="-0.15723357353000034 -0.001057900993545191 0.38466862476206165"/><mass value="0.11691679221413964"/><inertia ixx="6.37281152794581e-05" ixy="-6.172790181692056e-06" ixz="-9.500080831391702e-06" iyy="5.1424690637758375e-05" iyz="5.50391165997906e-06" izz="6.208322956023735e-05"/></inertial>
  </link>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="-0.008719513637251167 0.04816748657425461 0.0047631111178911695" rpy="0.5994719362675855 -0.2178127100400571 0.9969378690686641"/><axis xyz="0.2927293890428784 -0.8705449845840926 -0.3799716430706348"/><limit lower="-0.05" upper="0.1" effort="10.0" velocity="5.0"/></joint>
  <link name="l4">
    <inertial><origin xyz="0.02147134438845985 -0.015400150019982038 -0.0005695996758795854" rpy="-0.5056569232854728 0.9845462680612207 -0.8127918693892062"/><mass value="0.03740150400313448"/><inertia ixx="1.5862829848674158e-05" ixy="6.574608044934311e-06" ixz="-2.150656498423925e-06" iyy="2.1548656168392487e-05" iyz="2.3498122072036634e-06" izz="2.4596283789895317e-05"/></inertial>
  </link>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="-0.007739674634522423 -0.03628519960028475 0.061855485431320426" rpy="-0.3852535592801478 -0.07503730086378213 0.9310691969658578"/><axis xyz="0.5331817998631034 -0.24384165159046753 0.8259244676956523"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l5">
    <inertial><origin xyz="0.024423055762795527 -0.00727720161883047 -0.01894196402248371" rpy="-0.5787213521723533 0.4651368055911438 -0.14457710976377713"/><mass value="0.10226278166229924"/><inertia ixx="7.081017605911402e-05" ixy="-1.8776216375421955e-05" ixz="8.457187313658152e-06" iyy="6.055346882729999e-05" iyz="1.2481106426381154e-05" izz="7.747618877869554e-05"/></inertial>
  </link>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0.055567316560414984 -0.04269522094159957 0.07524103055647581" rpy="-0.7297166866842449 1.471850547291226 -0.9069829161731335"/><axis xyz="-0.022173371487494757 -1.3238730343180936 -1.0054586305137823"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
</robot>
