<?xml version='1.0' encoding='utf-8'?>
<robot name="toolbox">
  <link name="box">
    <inertial>
      <origin xyz="0.0 0.0 0.0609921" rpy="0.0 -0.0 0.0" />
      <mass value="5.0" />
      <inertia ixx="0.0728062" ixy="0.0" ixz="0.0" iyy="0.027994" iyz="0.0" izz="0.0806311" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.05" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.2 0.38 0.1" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.087 0.0 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.36 0.128" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.087 0.0 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.36 0.128" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -0.177 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.168 0.006 0.128" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.177 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.168 0.006 0.128" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.05" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.2 0.38 0.1" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.087 0.0 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.36 0.128" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.087 0.0 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.36 0.128" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -0.177 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.168 0.006 0.128" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.177 0.164" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.168 0.006 0.128" />
      </geometry>
    </collision>
  </link>
  <link name="lid">
    <inertial>
      <origin xyz="-0.09 0.0 0.006" rpy="0.0 -0.0 0.0" />
      <mass value="0.35" />
      <inertia ixx="0.0037842" ixy="0.0" ixz="0.0" iyy="0.0009492" iyz="0.0" izz="0.004725" />
    </inertial>
    <visual>
      <origin xyz="-0.09 0.0 0.006" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.18 0.36 0.012" />
      </geometry>
      <material name="lid_colour">
        <color rgba="0.7 0.55 0.4 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.09 0.0 0.006" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.18 0.36 0.012" />
      </geometry>
    </collision>
  </link>
  <joint name="lid_hinge" type="revolute">
    <parent link="box" />
    <child link="lid" />
    <origin xyz="0.09 0.0 0.228" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit effort="100.0" velocity="3.0" lower="0.0" upper="1.9" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
</robot>