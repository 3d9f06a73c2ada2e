<?xml version="1.0"?>
<!-- A YouBot-like mobile manipulator: a holonomic base (kinematic in the simulation, see
     youbot.robot.json), a 5-DOF arm (yaw, three pitches, wrist roll) and a 2-finger parallel
     gripper. Sizes and limits are close to the KUKA youBot's; only boxes, cylinders and spheres,
     because the simulation does not collide meshes. Units: metres, radians, kg (URDF). -->
<robot name="youbot">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.08"/>
      <mass value="20"/>
      <inertia ixx="0.27" ixy="0" ixz="0" iyy="0.6" iyz="0" izz="0.8"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.085"/>
      <geometry><box size="0.58 0.38 0.10"/></geometry>
    </collision>
  </link>

  <joint name="arm_joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="arm_link_1"/>
    <origin xyz="0.15 0 0.135"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="1.5" effort="30"/>
  </joint>
  <link name="arm_link_1">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="1.2"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.002"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.04" length="0.10"/></geometry>
    </collision>
  </link>

  <joint name="arm_joint_2" type="revolute">
    <parent link="arm_link_1"/>
    <child link="arm_link_2"/>
    <origin xyz="0.03 0 0.115"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="1.5" effort="30"/>
  </joint>
  <link name="arm_link_2">
    <inertial>
      <origin xyz="0 0 0.077"/>
      <mass value="1.0"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0005"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.077"/>
      <geometry><cylinder radius="0.03" length="0.155"/></geometry>
    </collision>
  </link>

  <joint name="arm_joint_3" type="revolute">
    <parent link="arm_link_2"/>
    <child link="arm_link_3"/>
    <origin xyz="0 0 0.155"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="1.5" effort="20"/>
  </joint>
  <link name="arm_link_3">
    <inertial>
      <origin xyz="0 0 0.067"/>
      <mass value="0.8"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.067"/>
      <geometry><cylinder radius="0.025" length="0.135"/></geometry>
    </collision>
  </link>

  <joint name="arm_joint_4" type="revolute">
    <parent link="arm_link_3"/>
    <child link="arm_link_4"/>
    <origin xyz="0 0 0.135"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="1.5" effort="10"/>
  </joint>
  <link name="arm_link_4">
    <inertial>
      <origin xyz="0 0 0.04"/>
      <mass value="0.5"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.025" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="arm_joint_5" type="revolute">
    <parent link="arm_link_4"/>
    <child link="gripper_palm"/>
    <origin xyz="0 0 0.08"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2.0" effort="5"/>
  </joint>
  <link name="gripper_palm">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><box size="0.04 0.10 0.05"/></geometry>
    </collision>
  </link>

  <!-- Fingers slide along the palm's y axis; a finger link's origin is its inner face, so a
       joint value is half the gap between the fingers. -->
  <joint name="gripper_finger_joint_l" type="prismatic">
    <parent link="gripper_palm"/>
    <child link="gripper_finger_l"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.03" velocity="0.05" effort="20"/>
  </joint>
  <link name="gripper_finger_l">
    <inertial>
      <origin xyz="0 0.005 0.025"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
    <collision>
      <origin xyz="0 0.005 0.025"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </collision>
  </link>
  <joint name="gripper_finger_joint_r" type="prismatic">
    <parent link="gripper_palm"/>
    <child link="gripper_finger_r"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.03" velocity="0.05" effort="20"/>
  </joint>
  <link name="gripper_finger_r">
    <inertial>
      <origin xyz="0 -0.005 0.025"/>
      <mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.005 0.025"/>
      <geometry><box size="0.02 0.01 0.05"/></geometry>
    </collision>
  </link>

  <!-- Between the finger tips' middles: where a grasped object's centre should be. -->
  <joint name="gripper_grasp_joint" type="fixed">
    <parent link="gripper_palm"/>
    <child link="gripper_grasp"/>
    <origin xyz="0 0 0.08"/>
  </joint>
  <link name="gripper_grasp"/>
</robot>
