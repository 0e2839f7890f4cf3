<?xml version="1.0"?>
<!-- scripts/pinocchio_reference.py -->
<robot name="chain7">
  <link name="base_link">
    <inertial><origin xyz="0.0 0.0 0.005" rpy="0.5009171411957303 -0.17771895595875398 0.15646042633339752"/><mass value="1.8"/><inertia ixx="0.0008299548224852469" ixy="-9.812284607625038e-05" ixz="-2.503534181249876e-05" iyy="0.0014343813832679393" iyz="8.773140704603881e-07" izz="0.0007927197635034328"/></inertial>
  </link>
  <link name="rotor0">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="5.298539369546813e-06" ixy="0.0" ixz="0.0" iyy="6.710038702597451e-06" iyz="0.0" izz="2.2509315433532454e-06"/></inertial>
  </link>
  <joint name="rotor0_joint" type="continuous"><parent link="base_link"/><child link="rotor0"/><origin xyz="0.25 0.0 -0.003112484226841048" rpy="0.0 -0.018906819866556512 0.0"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor0_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor0_joint</jointName><linkName>rotor0</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>948.5340870585294</maxRotVelocity><motorConstant>1.110269480316823e-05</motorConstant><momentConstant>0.01763496291606724</momentConstant><motorNumber>0</motorNumber></plugin></gazebo>
  <link name="rotor1">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="4.487684809446748e-06" ixy="0.0" ixz="0.0" iyy="3.6495465661592067e-06" iyz="0.0" izz="1.8701728677711933e-06"/></inertial>
  </link>
  <joint name="rotor1_joint" type="continuous"><parent link="base_link"/><child link="rotor1"/><origin xyz="0.1767766952966369 0.17677669529663687 0.024972053040406426" rpy="-0.0 0.04693779173411203 0.7853981633974483"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor1_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor1_joint</jointName><linkName>rotor1</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>973.8636337585754</maxRotVelocity><motorConstant>1.1056623290965467e-05</motorConstant><momentConstant>0.02805376359895259</momentConstant><motorNumber>1</motorNumber></plugin></gazebo>
  <link name="rotor2">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="9.122151620144483e-06" ixy="0.0" ixz="0.0" iyy="2.5985205977993825e-06" iyz="0.0" izz="6.940382502280383e-06"/></inertial>
  </link>
  <joint name="rotor2_joint" type="continuous"><parent link="base_link"/><child link="rotor2"/><origin xyz="1.5308084989341915e-17 0.25 -0.016156067782063667" rpy="0.0 -0.0537865069353535 1.5707963267948966"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor2_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor2_joint</jointName><linkName>rotor2</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>773.1778128956012</maxRotVelocity><motorConstant>9.189644292601898e-06</motorConstant><momentConstant>0.02300042125444049</momentConstant><motorNumber>2</motorNumber></plugin></gazebo>
  <link name="rotor3">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="2.1317391767351925e-06" ixy="0.0" ixz="0.0" iyy="3.0273098587781753e-06" iyz="0.0" izz="4.262315453126461e-06"/></inertial>
  </link>
  <joint name="rotor3_joint" type="continuous"><parent link="base_link"/><child link="rotor3"/><origin xyz="-0.17677669529663687 0.1767766952966369 -0.0030465881058318357" rpy="-0.0 -0.052785695059102446 2.356194490192345"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor3_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor3_joint</jointName><linkName>rotor3</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>949.9521915593884</maxRotVelocity><motorConstant>6.273888847283673e-06</motorConstant><momentConstant>0.02993089818742934</momentConstant><motorNumber>3</motorNumber></plugin></gazebo>
  <link name="rotor4">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="2.3979009876658677e-06" ixy="0.0" ixz="0.0" iyy="4.629573396457622e-06" iyz="0.0" izz="6.35755533881215e-06"/></inertial>
  </link>
  <joint name="rotor4_joint" type="continuous"><parent link="base_link"/><child link="rotor4"/><origin xyz="-0.25 3.061616997868383e-17 0.032996384608599605" rpy="0.0 -0.08606683685412747 3.141592653589793"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor4_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor4_joint</jointName><linkName>rotor4</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>831.1589286073815</maxRotVelocity><motorConstant>1.0723057355462558e-05</motorConstant><momentConstant>0.022838835589447465</momentConstant><motorNumber>4</motorNumber></plugin></gazebo>
  <link name="rotor5">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="7.924181091446521e-06" ixy="0.0" ixz="0.0" iyy="9.708284816802412e-06" iyz="0.0" izz="1.468477011593148e-05"/></inertial>
  </link>
  <joint name="rotor5_joint" type="continuous"><parent link="base_link"/><child link="rotor5"/><origin xyz="-0.17677669529663692 -0.17677669529663687 0.029068081150705135" rpy="-0.0 0.023936888452456118 3.9269908169872414"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor5_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor5_joint</jointName><linkName>rotor5</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>799.0495710388759</maxRotVelocity><motorConstant>6.0182023698556115e-06</motorConstant><momentConstant>0.026612504590336636</momentConstant><motorNumber>5</motorNumber></plugin></gazebo>
  <link name="rotor6">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="7.160964056240246e-06" ixy="0.0" ixz="0.0" iyy="9.14427416627963e-06" iyz="0.0" izz="1.0888676997826576e-05"/></inertial>
  </link>
  <joint name="rotor6_joint" type="continuous"><parent link="base_link"/><child link="rotor6"/><origin xyz="-4.592425496802574e-17 -0.25 0.02891559370768065" rpy="0.0 0.004790062055088695 4.71238898038469"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor6_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor6_joint</jointName><linkName>rotor6</linkName><turningDirection>ccw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>770.77580753798</maxRotVelocity><motorConstant>1.0100372262968825e-05</motorConstant><momentConstant>0.016157134992936955</momentConstant><motorNumber>6</motorNumber></plugin></gazebo>
  <link name="rotor7">
    <inertial><origin xyz="0.0 0.0 0.002" rpy="0.0 0.0 0.0"/><mass value="0.01"/><inertia ixx="9.80900612645035e-06" ixy="0.0" ixz="0.0" iyy="5.304349635239083e-06" iyz="0.0" izz="9.44556320758347e-06"/></inertial>
  </link>
  <joint name="rotor7_joint" type="continuous"><parent link="base_link"/><child link="rotor7"/><origin xyz="0.17677669529663684 -0.17677669529663692 0.03556325602694482" rpy="-0.0 -0.09493161253365844 5.497787143782138"/><axis xyz="0.0 0.0 1.0"/></joint>
  <gazebo><plugin name="rotor7_model" filename="librotors_gazebo_motor_model.so"><jointName>rotor7_joint</jointName><linkName>rotor7</linkName><turningDirection>cw</turningDirection><timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown><maxRotVelocity>821.6766817355348</maxRotVelocity><motorConstant>6.4115789274520726e-06</motorConstant><momentConstant>0.010579334265533733</momentConstant><motorNumber>7</motorNumber></plugin></gazebo>
  <link name="l1">
    <inertial><origin xyz="0.02698175134860179 0.011885131810128909 0.018810468387323934" rpy="0.0004546563358773792 -0.8936120375448526 -0.05159561664182055"/><mass value="0.08619596433362653"/><inertia ixx="3.1821078145391544e-05" ixy="-8.22582417413081e-06" ixz="-6.821385860731875e-06" iyy="7.490332114837165e-05" iyz="-2.91931113353533e-06" izz="7.875628691431224e-05"/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><origin xyz="0.0 0.0 -0.05" rpy="-1.290190898996634 0.1358391113664421 0.7377226262658585"/><axis xyz="0.2082614735680202 -0.4178640783451392 -0.5032861655849243"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l2">
    <inertial><origin xyz="0.006747964396197632 0.019284282795281715 -0.015123589593753246" rpy="-0.5893201013038616 -0.36136500087648193 0.7410481430380083"/><mass value="0.09826578796427175"/><inertia ixx="4.832725570911061e-05" ixy="-3.768257846151278e-06" ixz="-8.186285069505615e-06" iyy="8.404512146911149e-05" iyz="-1.299120723363172e-05" izz="6.128607464896277e-05"/></inertial>
  </link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.06460871618275622 -0.005326813331492167 0.046102689991193505" rpy="1.4022409430223308 0.08249296616200952 -0.992000580982244"/><axis xyz="-0.09700448809601786 -0.4987931819695949 -0.1930141851521616"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l3">
    <inertial><origin xyz="-0.009452931607579304 -0.008034662480147142 0.015594881501753255" rpy="-0.2155301172075883 0.9400603590469094 0.3121124516330489"/><mass value="0.07918843146412621"/><inertia ixx="3.0027554749659677e-05" ixy="-1.5739708908238583e-06" ixz="-3.155470451348077e-07" iyy="2.696932233819983e-05" iyz="2.2942032525623472e-06" izz="2.3667909909537344e-05"/></inertial>
  </link>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="-0.012230942977610487 0.018288509751366658 0.06341957529507085" rpy="0.8320273345905931 -0.24061496127534943 -0.7099128109676591"/><axis xyz="0.4464983066238551 0.6756445713046242 0.6087068571667663"/><limit lower="-0.05" upper="0.1" effort="10.0" velocity="5.0"/></joint>
  <link name="l4">
    <inertial><origin xyz="-0.002851749172680936 -0.012406211915096377 0.017995711768593332" rpy="0.31381259372023074 -0.9991001126364372 -0.9743261999917636"/><mass value="0.04618432885513163"/><inertia ixx="3.184394576619153e-05" ixy="4.976764361629668e-06" ixz="-8.951520602332705e-07" iyy="1.7355653514324015e-05" iyz="3.5471002599461228e-06" izz="3.0308186758862476e-05"/></inertial>
  </link>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.029414422584729122 0.0003681368671711177 0.05597433196308198" rpy="-0.0545244507506768 -1.099742285071859 -0.564041225556948"/><axis xyz="0.0403395342414969 -0.3600617614914375 1.0281483707705323"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l5">
    <inertial><origin xyz="-0.024152610985402695 -0.005982257009149002 0.020741732292153564" rpy="-0.6116892978327977 0.1170837438595369 0.7569736760392678"/><mass value="0.08253639805667883"/><inertia ixx="3.5357954574072084e-05" ixy="6.269541960433655e-07" ixz="-2.7182350457527934e-06" iyy="4.6602413910882245e-05" iyz="-2.792453847677135e-06" izz="4.227605811974573e-05"/></inertial>
  </link>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0.04443150561725377 0.03730680456272864 0.03967943279029994" rpy="0.4642348268668637 -0.16183693445776592 0.8216857047167805"/><axis xyz="-0.7617747732933663 0.47267978782977665 0.00498691968600534"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l6">
    <inertial><origin xyz="-0.019054851064134598 -0.020733915714300423 -0.011094740146619902" rpy="-0.09481161299609253 0.08946228074846863 -0.10539115012840106"/><mass value="0.10681218470981908"/><inertia ixx="0.00010355176685820875" ixy="-2.1473741626386625e-06" ixz="5.846006570284015e-06" iyy="0.00011422399190528884" iyz="7.629847877709045e-06" izz="9.702709588936416e-05"/></inertial>
  </link>
  <joint name="j6" type="revolute"><parent link="l5"/><child link="l6"/><origin xyz="-0.04052382169400133 -0.03410077419076846 5.617151884437788e-05" rpy="-0.860483128795154 1.0287263617312887 -0.8075682644786538"/><axis xyz="0.2186718997371954 1.2702419382183738 1.1172757121843053"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
  <link name="l7">
    <inertial><origin xyz="-0.01988585290650105 -0.02648436218603898 0.008236116749955981" rpy="0.8468326406925042 0.6079202449106587 0.6663814925685412"/><mass value="0.08461321741319647"/><inertia ixx="4.217631535666408e-05" ixy="-1.3662805047738187e-05" ixz="-7.906173040746744e-06" iyy="5.699173109222604e-05" iyz="-6.212450965102272e-06" izz="3.3209540411558487e-05"/></inertial>
  </link>
  <joint name="j7" type="revolute"><parent link="l6"/><child link="l7"/><origin xyz="-0.06987590373247235 0.030568963387333364 -0.05941886810899806" rpy="1.1289807672150864 1.0547254135061994 -0.7232573148613056"/><axis xyz="-0.9143575161175764 0.33803299898215156 0.4348263605172787"/><limit lower="-2.5" upper="2.5" effort="1.0" velocity="5.0"/></joint>
</robot>
