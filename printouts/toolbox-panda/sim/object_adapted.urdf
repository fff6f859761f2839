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
  <link name="adaptation">
    <inertial>
      <origin xyz="-1.1142768951482661e-19 3.049318610115481e-19 0.008765526246461468" rpy="0.0 -0.0 0.0" />
      <mass value="0.009494233387211804" />
      <inertia ixx="8.905588648036221e-07" ixy="-2.9681649649663092e-18" ixz="1.0923434078767768e-23" iyy="1.0670532078449458e-06" iyz="2.676734194466337e-23" izz="1.2438047890856992e-06" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_05f91d70cfcd0f96.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.01" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.0241205495595932 0.0241205495595932 0.02" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.042120549559593205 0.0301205495595932 0.003" />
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
  <joint name="adaptation_mount" type="fixed">
    <parent link="lid" />
    <child link="adaptation" />
    <origin xyz="-0.145 0.0 0.012" rpy="0.0 -0.0 1.5707963267948963" />
  </joint>
</robot>