<?xml version='1.0' encoding='utf-8'?>
<robot name="mesh_cabinet">
  <link name="body">
    <inertial>
      <origin xyz="0.0356862 0.0 0.225" rpy="0.0 -0.0 0.0" />
      <mass value="12.0" />
      <inertia ixx="0.596601" ixy="0.0" ixz="0.0" iyy="0.479584" iyz="0.0" izz="0.42281" />
    </inertial>
    <visual name="body_left">
      <geometry>
        <mesh filename="meshes/body_left.obj" />
      </geometry>
      <material name="body_wood">
        <color rgba="0.72 0.58 0.42 1.0" />
      </material>
    </visual>
    <visual name="body_right">
      <geometry>
        <mesh filename="meshes/body_right.obj" />
      </geometry>
      <material name="body_wood">
        <color rgba="0.72 0.58 0.42 1.0" />
      </material>
    </visual>
    <visual name="body_back">
      <geometry>
        <mesh filename="meshes/body_back.obj" />
      </geometry>
      <material name="body_wood">
        <color rgba="0.72 0.58 0.42 1.0" />
      </material>
    </visual>
    <visual name="body_top">
      <geometry>
        <mesh filename="meshes/body_top.obj" />
      </geometry>
      <material name="body_wood">
        <color rgba="0.72 0.58 0.42 1.0" />
      </material>
    </visual>
    <visual name="body_bottom">
      <geometry>
        <mesh filename="meshes/body_bottom.obj" />
      </geometry>
      <material name="body_wood">
        <color rgba="0.72 0.58 0.42 1.0" />
      </material>
    </visual>
    <collision name="body_left">
      <geometry>
        <mesh filename="meshes/body_left.obj" />
      </geometry>
    </collision>
    <collision name="body_right">
      <geometry>
        <mesh filename="meshes/body_right.obj" />
      </geometry>
    </collision>
    <collision name="body_back">
      <geometry>
        <mesh filename="meshes/body_back.obj" />
      </geometry>
    </collision>
    <collision name="body_top">
      <geometry>
        <mesh filename="meshes/body_top.obj" />
      </geometry>
    </collision>
    <collision name="body_bottom">
      <geometry>
        <mesh filename="meshes/body_bottom.obj" />
      </geometry>
    </collision>
  </link>
  <link name="door">
    <inertial>
      <origin xyz="-0.009 0.2 0.0" rpy="0.0 -0.0 0.0" />
      <mass value="1.5" />
      <inertia ixx="0.044244" ixy="0.0" ixz="0.0" iyy="0.0246825" iyz="0.0" izz="0.0196425" />
    </inertial>
    <visual name="door">
      <origin xyz="-0.009 0.2 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/door_mm.obj" scale="0.001 0.001 0.001" />
      </geometry>
      <material name="door_paint">
        <color rgba="0.85 0.82 0.75 1.0" />
      </material>
    </visual>
    <collision name="door">
      <origin xyz="-0.009 0.2 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/door_mm.obj" scale="0.001 0.001 0.001" />
      </geometry>
    </collision>
  </link>
  <joint name="door_hinge" type="revolute">
    <parent link="body" />
    <child link="door" />
    <origin xyz="-0.177 -0.2 0.225" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit effort="50.0" velocity="3.0" lower="0.0" upper="1.6" />
    <dynamics damping="0.2" friction="0.0" />
  </joint>
</robot>