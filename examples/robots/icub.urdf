<?xml version="1.0"?>
<!-- An iCub-like upper body on a fixed stand: torso pitch/roll/yaw, a 3-DOF neck (pitch, roll,
     yaw) with a camera, and two 7-DOF arms (shoulder pitch/roll/yaw, elbow, wrist
     pronosupination/pitch/yaw) with a 6-axis F/T sensor between wrist and hand (a fixed joint the
     simulation keeps to measure its load) and a 3-finger hand (thumb against index and middle
     finger, prismatic so that the grasp rule of the simulation works as on the other robots).
     Joint names follow the iCub's; sizes and limits are close to it. Only boxes, cylinders and
     spheres (the simulation does not collide meshes). Units: metres, radians, kg (URDF). -->
<robot name="icub">
  <link name="root_link">
    <inertial><origin xyz="0 0 0.3"/><mass value="10"/><inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.3"/></inertial>
    <collision><origin xyz="-0.05 0 0.25"/><geometry><cylinder radius="0.06" length="0.5"/></geometry></collision>
  </link>
  <joint name="torso_pitch" type="revolute">
    <parent link="root_link"/><child link="torso_1"/><origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.35" upper="1.2" velocity="0.8" effort="80"/>
  </joint>
  <link name="torso_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="torso_roll" type="revolute">
    <parent link="torso_1"/><child link="torso_2"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" velocity="0.8" effort="80"/>
  </joint>
  <link name="torso_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="torso_yaw" type="revolute">
    <parent link="torso_2"/><child link="chest"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-0.8" upper="0.8" velocity="0.8" effort="60"/>
  </joint>
  <link name="chest">
    <inertial><origin xyz="0 0 0.12"/><mass value="4.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial>
    <collision><origin xyz="-0.01 0 0.12"/><geometry><box size="0.1 0.16 0.24"/></geometry></collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="chest"/><child link="neck_1"/><origin xyz="0 0 0.26" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.6" upper="0.5" velocity="1.5" effort="10"/>
  </joint>
  <link name="neck_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.2"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="neck_roll" type="revolute">
    <parent link="neck_1"/><child link="neck_2"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.35" upper="0.35" velocity="1.5" effort="10"/>
  </joint>
  <link name="neck_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.2"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="neck_yaw" type="revolute">
    <parent link="neck_2"/><child link="head"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-0.9" upper="0.9" velocity="1.5" effort="10"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0 0 0.07"/><mass value="1.2"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
    <collision><origin xyz="0 0 0.07"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="eyes_fixed" type="fixed">
    <parent link="head"/><child link="camera"/><origin xyz="0.06 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="camera">
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="chest"/><child link="l_shoulder_1"/><origin xyz="0 0.11 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3.0" upper="0.5" velocity="1.2" effort="40"/>
  </joint>
  <link name="l_shoulder_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_1"/><child link="l_shoulder_2"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.1" upper="2.8" velocity="1.2" effort="40"/>
  </joint>
  <link name="l_shoulder_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="l_shoulder_2"/><child link="l_upper_arm"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-0.6" upper="1.3" velocity="1.2" effort="30"/>
  </joint>
  <link name="l_upper_arm">
    <inertial><origin xyz="0 0 -0.076"/><mass value="0.9"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
    <collision><origin xyz="0 0 -0.076"/><geometry><cylinder radius="0.03" length="0.152"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/><origin xyz="0 0 -0.152" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.85" upper="0.0" velocity="1.5" effort="20"/>
  </joint>
  <link name="l_forearm">
    <inertial><origin xyz="0 0 -0.068"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 -0.068"/><geometry><cylinder radius="0.025" length="0.137"/></geometry></collision>
  </link>
  <joint name="l_wrist_prosup" type="revolute">
    <parent link="l_forearm"/><child link="l_wrist_1"/><origin xyz="0 0 -0.137" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.0" upper="1.0" velocity="2.0" effort="8"/>
  </joint>
  <link name="l_wrist_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_wrist_1"/><child link="l_wrist_2"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.1" upper="0.5" velocity="2.0" effort="8"/>
  </joint>
  <link name="l_wrist_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_wrist_2"/><child link="l_wrist_3"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.35" upper="0.45" velocity="2.0" effort="8"/>
  </joint>
  <link name="l_wrist_3">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="l_wrist_ft" type="fixed">
    <parent link="l_wrist_3"/><child link="l_hand"/><origin xyz="0 0 -0.01" rpy="0 0 0"/>
  </joint>
  <link name="l_hand">
    <inertial><origin xyz="0 0 -0.035"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <collision><origin xyz="0 0 -0.035"/><geometry><box size="0.025 0.06 0.07"/></geometry></collision>
  </link>
  <joint name="l_hand_thumb" type="prismatic">
    <parent link="l_hand"/><child link="l_thumb"/><origin xyz="0 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.035" velocity="0.06" effort="20"/>
  </joint>
  <link name="l_thumb">
    <inertial><origin xyz="0 0.004 -0.02"/><mass value="0.03"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 0.004 -0.02"/><geometry><box size="0.016 0.008 0.04"/></geometry></collision>
  </link>
  <joint name="l_hand_index" type="prismatic">
    <parent link="l_hand"/><child link="l_index"/><origin xyz="0.009 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.035" velocity="0.06" effort="15"/>
  </joint>
  <link name="l_index">
    <inertial><origin xyz="0 -0.004 -0.02"/><mass value="0.02"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 -0.004 -0.02"/><geometry><box size="0.008 0.008 0.04"/></geometry></collision>
  </link>
  <joint name="l_hand_middle" type="prismatic">
    <parent link="l_hand"/><child link="l_middle"/><origin xyz="-0.009 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.035" velocity="0.06" effort="15"/>
  </joint>
  <link name="l_middle">
    <inertial><origin xyz="0 -0.004 -0.02"/><mass value="0.02"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 -0.004 -0.02"/><geometry><box size="0.008 0.008 0.04"/></geometry></collision>
  </link>
  <joint name="l_grasp_fixed" type="fixed">
    <parent link="l_hand"/><child link="l_grasp"/><origin xyz="0 0 -0.09" rpy="0 0 0"/>
  </joint>
  <link name="l_grasp">
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="chest"/><child link="r_shoulder_1"/><origin xyz="0 -0.11 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3.0" upper="0.5" velocity="1.2" effort="40"/>
  </joint>
  <link name="r_shoulder_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_1"/><child link="r_shoulder_2"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-2.8" upper="0.1" velocity="1.2" effort="40"/>
  </joint>
  <link name="r_shoulder_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="r_shoulder_2"/><child link="r_upper_arm"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.3" upper="0.6" velocity="1.2" effort="30"/>
  </joint>
  <link name="r_upper_arm">
    <inertial><origin xyz="0 0 -0.076"/><mass value="0.9"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
    <collision><origin xyz="0 0 -0.076"/><geometry><cylinder radius="0.03" length="0.152"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/><origin xyz="0 0 -0.152" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.85" upper="0.0" velocity="1.5" effort="20"/>
  </joint>
  <link name="r_forearm">
    <inertial><origin xyz="0 0 -0.068"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 -0.068"/><geometry><cylinder radius="0.025" length="0.137"/></geometry></collision>
  </link>
  <joint name="r_wrist_prosup" type="revolute">
    <parent link="r_forearm"/><child link="r_wrist_1"/><origin xyz="0 0 -0.137" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.0" upper="1.0" velocity="2.0" effort="8"/>
  </joint>
  <link name="r_wrist_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_wrist_1"/><child link="r_wrist_2"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.1" upper="0.5" velocity="2.0" effort="8"/>
  </joint>
  <link name="r_wrist_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_wrist_2"/><child link="r_wrist_3"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.45" upper="0.35" velocity="2.0" effort="8"/>
  </joint>
  <link name="r_wrist_3">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="r_wrist_ft" type="fixed">
    <parent link="r_wrist_3"/><child link="r_hand"/><origin xyz="0 0 -0.01" rpy="0 0 0"/>
  </joint>
  <link name="r_hand">
    <inertial><origin xyz="0 0 -0.035"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <collision><origin xyz="0 0 -0.035"/><geometry><box size="0.025 0.06 0.07"/></geometry></collision>
  </link>
  <joint name="r_hand_thumb" type="prismatic">
    <parent link="r_hand"/><child link="r_thumb"/><origin xyz="0 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.035" velocity="0.06" effort="20"/>
  </joint>
  <link name="r_thumb">
    <inertial><origin xyz="0 -0.004 -0.02"/><mass value="0.03"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 -0.004 -0.02"/><geometry><box size="0.016 0.008 0.04"/></geometry></collision>
  </link>
  <joint name="r_hand_index" type="prismatic">
    <parent link="r_hand"/><child link="r_index"/><origin xyz="0.009 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.035" velocity="0.06" effort="15"/>
  </joint>
  <link name="r_index">
    <inertial><origin xyz="0 0.004 -0.02"/><mass value="0.02"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 0.004 -0.02"/><geometry><box size="0.008 0.008 0.04"/></geometry></collision>
  </link>
  <joint name="r_hand_middle" type="prismatic">
    <parent link="r_hand"/><child link="r_middle"/><origin xyz="-0.009 0 -0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.035" velocity="0.06" effort="15"/>
  </joint>
  <link name="r_middle">
    <inertial><origin xyz="0 0.004 -0.02"/><mass value="0.02"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 0.004 -0.02"/><geometry><box size="0.008 0.008 0.04"/></geometry></collision>
  </link>
  <joint name="r_grasp_fixed" type="fixed">
    <parent link="r_hand"/><child link="r_grasp"/><origin xyz="0 0 -0.09" rpy="0 0 0"/>
  </joint>
  <link name="r_grasp">
  </link>
</robot>
