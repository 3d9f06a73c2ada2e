<?xml version="1.0"?>
<!-- An ARMAR-like humanoid upper body: holonomic platform, hip pitch, two 7-DOF arms with
     2-finger hands, and a pan/tilt head with a camera. Simple shapes only; metres, radians. -->
<robot name="armar">
  <link name="Platform">
    <inertial><origin xyz="0 0 0.15"/><mass value="60"/><inertia ixx="2.0" ixy="0" ixz="0" iyy="2.0" iyz="0" izz="2.0"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.35" length="0.3"/></geometry></collision>
  </link>
  <joint name="Hip Pitch" type="revolute">
    <parent link="Platform"/><child link="Torso"/><origin xyz="0 0 0.9" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.3" upper="0.6" velocity="0.5" effort="200"/>
  </joint>
  <link name="Torso">
    <inertial><origin xyz="0 0 0.25"/><mass value="15"/><inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/></inertial>
    <collision><origin xyz="0 0 0.25"/><geometry><box size="0.25 0.4 0.5"/></geometry></collision>
  </link>
  <joint name="Neck Yaw" type="revolute">
    <parent link="Torso"/><child link="Neck"/><origin xyz="0 0 0.55" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" velocity="1.5" effort="10"/>
  </joint>
  <link name="Neck">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="Neck Pitch" type="revolute">
    <parent link="Neck"/><child link="Head"/><origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" velocity="1.5" effort="10"/>
  </joint>
  <link name="Head">
    <inertial><origin xyz="0 0 0.1"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.11"/></geometry></collision>
  </link>
  <joint name="Camera Joint" type="fixed">
    <parent link="Head"/><child link="Camera"/><origin xyz="0.1 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="Camera">
  </link>
  <joint name="Shoulder 1 L" type="revolute">
    <parent link="Torso"/><child link="Shoulder1 L"/><origin xyz="0 0.25 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3.0" upper="1.0" velocity="1.2" effort="80"/>
  </joint>
  <link name="Shoulder1 L">
    <inertial><origin xyz="0 0 0"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="Shoulder 2 L" type="revolute">
    <parent link="Shoulder1 L"/><child link="Shoulder2 L"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.2" upper="1.6" velocity="1.2" effort="80"/>
  </joint>
  <link name="Shoulder2 L">
    <inertial><origin xyz="0 0 0"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="Upperarm L" type="revolute">
    <parent link="Shoulder2 L"/><child link="Upperarm L"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" velocity="1.2" effort="60"/>
  </joint>
  <link name="Upperarm L">
    <inertial><origin xyz="0 0 -0.15"/><mass value="2.0"/><inertia ixx="0.015" ixy="0" ixz="0" iyy="0.015" iyz="0" izz="0.015"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
  </link>
  <joint name="Elbow L" type="revolute">
    <parent link="Upperarm L"/><child link="Forearm L"/><origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2.2" upper="0.0" velocity="1.5" effort="40"/>
  </joint>
  <link name="Forearm L">
    <inertial><origin xyz="0 0 -0.135"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.135"/><geometry><cylinder radius="0.04" length="0.27"/></geometry></collision>
  </link>
  <joint name="Underarm L" type="revolute">
    <parent link="Forearm L"/><child link="Wrist0 L"/><origin xyz="0 0 -0.27" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" velocity="2.0" effort="20"/>
  </joint>
  <link name="Wrist0 L">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="Wrist 1 L" type="revolute">
    <parent link="Wrist0 L"/><child link="Wrist1 L"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.6" upper="0.6" velocity="2.0" effort="20"/>
  </joint>
  <link name="Wrist1 L">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="Wrist 2 L" type="revolute">
    <parent link="Wrist1 L"/><child link="Hand L"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.6" upper="0.6" velocity="2.0" effort="20"/>
  </joint>
  <link name="Hand L">
    <inertial><origin xyz="0 0 -0.04"/><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.09 0.08"/></geometry></collision>
  </link>
  <joint name="Finger 1 L" type="prismatic">
    <parent link="Hand L"/><child link="Finger1 L"/><origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" velocity="0.06" effort="30"/>
  </joint>
  <link name="Finger1 L">
    <inertial><origin xyz="0 0.005 -0.03"/><mass value="0.05"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 0.005 -0.03"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="Finger 2 L" type="prismatic">
    <parent link="Hand L"/><child link="Finger2 L"/><origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" velocity="0.06" effort="30"/>
  </joint>
  <link name="Finger2 L">
    <inertial><origin xyz="0 -0.005 -0.03"/><mass value="0.05"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 -0.005 -0.03"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="Grasp Joint L" type="fixed">
    <parent link="Hand L"/><child link="Grasp L"/><origin xyz="0 0 -0.11" rpy="0 0 0"/>
  </joint>
  <link name="Grasp L">
  </link>
  <joint name="Shoulder 1 R" type="revolute">
    <parent link="Torso"/><child link="Shoulder1 R"/><origin xyz="0 -0.25 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3.0" upper="1.0" velocity="1.2" effort="80"/>
  </joint>
  <link name="Shoulder1 R">
    <inertial><origin xyz="0 0 0"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="Shoulder 2 R" type="revolute">
    <parent link="Shoulder1 R"/><child link="Shoulder2 R"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-1.6" upper="0.2" velocity="1.2" effort="80"/>
  </joint>
  <link name="Shoulder2 R">
    <inertial><origin xyz="0 0 0"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="Upperarm R" type="revolute">
    <parent link="Shoulder2 R"/><child link="Upperarm R"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" velocity="1.2" effort="60"/>
  </joint>
  <link name="Upperarm R">
    <inertial><origin xyz="0 0 -0.15"/><mass value="2.0"/><inertia ixx="0.015" ixy="0" ixz="0" iyy="0.015" iyz="0" izz="0.015"/></inertial>
    <collision><origin xyz="0 0 -0.15"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
  </link>
  <joint name="Elbow R" type="revolute">
    <parent link="Upperarm R"/><child link="Forearm R"/><origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2.2" upper="0.0" velocity="1.5" effort="40"/>
  </joint>
  <link name="Forearm R">
    <inertial><origin xyz="0 0 -0.135"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.135"/><geometry><cylinder radius="0.04" length="0.27"/></geometry></collision>
  </link>
  <joint name="Underarm R" type="revolute">
    <parent link="Forearm R"/><child link="Wrist0 R"/><origin xyz="0 0 -0.27" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" velocity="2.0" effort="20"/>
  </joint>
  <link name="Wrist0 R">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="Wrist 1 R" type="revolute">
    <parent link="Wrist0 R"/><child link="Wrist1 R"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.6" upper="0.6" velocity="2.0" effort="20"/>
  </joint>
  <link name="Wrist1 R">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="Wrist 2 R" type="revolute">
    <parent link="Wrist1 R"/><child link="Hand R"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.6" upper="0.6" velocity="2.0" effort="20"/>
  </joint>
  <link name="Hand R">
    <inertial><origin xyz="0 0 -0.04"/><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 -0.04"/><geometry><box size="0.04 0.09 0.08"/></geometry></collision>
  </link>
  <joint name="Finger 1 R" type="prismatic">
    <parent link="Hand R"/><child link="Finger1 R"/><origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" velocity="0.06" effort="30"/>
  </joint>
  <link name="Finger1 R">
    <inertial><origin xyz="0 0.005 -0.03"/><mass value="0.05"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 0.005 -0.03"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="Finger 2 R" type="prismatic">
    <parent link="Hand R"/><child link="Finger2 R"/><origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="0" upper="0.04" velocity="0.06" effort="30"/>
  </joint>
  <link name="Finger2 R">
    <inertial><origin xyz="0 -0.005 -0.03"/><mass value="0.05"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
    <collision><origin xyz="0 -0.005 -0.03"/><geometry><box size="0.02 0.01 0.06"/></geometry></collision>
  </link>
  <joint name="Grasp Joint R" type="fixed">
    <parent link="Hand R"/><child link="Grasp R"/><origin xyz="0 0 -0.11" rpy="0 0 0"/>
  </joint>
  <link name="Grasp R">
  </link>
</robot>
