<?xml version='1.0' encoding='utf-8'?>
<robot name="drawer">
  <link name="cabinet">
    <inertial>
      <origin xyz="0.00965309 0.0 0.131711" rpy="0.0 -0.0 0.0" />
      <mass value="20.0" />
      <inertia ixx="0.519813" ixy="0.0" ixz="-0.0093227" iyy="0.452103" iyz="0.0" izz="0.644938" />
    </inertial>
    <visual>
      <origin xyz="0.0 -0.2175 0.18" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.015 0.36" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.2175 0.18" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.015 0.36" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.1925 0.0 0.18" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.015 0.42 0.36" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.3525" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.42 0.015" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.1075" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.42 0.215" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 -0.2175 0.18" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.015 0.36" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.2175 0.18" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.015 0.36" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.1925 0.0 0.18" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.015 0.42 0.36" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.3525" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.42 0.015" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.1075" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.4 0.42 0.215" />
      </geometry>
    </collision>
  </link>
  <link name="drawer">
    <inertial>
      <origin xyz="0.137293 0.0 -0.0208138" rpy="0.0 -0.0 0.0" />
      <mass value="1.0" />
      <inertia ixx="0.0200478" ixy="0.0" ixz="0.000981454" iyy="0.0188905" iyz="0.0" izz="0.036284" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.415 0.125" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.18 0.0 -0.0535" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.34 0.405 0.008" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.18 -0.1985 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.34 0.008 0.105" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.18 0.1985 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.34 0.008 0.105" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.346 0.0 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.008 0.405 0.105" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.415 0.125" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.18 0.0 -0.0535" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.34 0.405 0.008" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.18 -0.1985 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.34 0.008 0.105" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.18 0.1985 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.34 0.008 0.105" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.346 0.0 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.008 0.405 0.105" />
      </geometry>
    </collision>
  </link>
  <link name="adaptation">
    <inertial>
      <origin xyz="3.469446951953614e-18 2.168404344971009e-19 0.032433142329899585" rpy="0.0 -0.0 0.0" />
      <mass value="0.017250576032906553" />
      <inertia ixx="1.6600759874478014e-05" ixy="8.838829858199613e-16" ixz="1.887479061474048e-21" iyy="6.835966022321787e-05" iyz="3.1457984357900804e-22" izz="5.2062701452914055e-05" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_6d19a8ae2bbba696.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull0_69ab3e2e5a470a55.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull1_ab2671bf67a498ad.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part2">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull2_c08879ef824af813.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part3">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull3_a6f7e9408c77036f.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part4">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull4_17b3a38e9bd0fea6.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part5">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull5_357acfae45572717.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part6">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull6_a6db0bba5df3782c.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part7">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull7_78b86f779c2cc2a5.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part8">
      <origin xyz="0.0 0.0 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.18600000000000003 0.014 0.003" />
      </geometry>
    </collision>
  </link>
  <joint name="drawer_slide" type="prismatic">
    <parent link="cabinet" />
    <child link="drawer" />
    <origin xyz="-0.19 0.0 0.28" rpy="0.0 -0.0 0.0" />
    <axis xyz="-1.0 0.0 0.0" />
    <limit effort="100.0" velocity="3.0" lower="0.0" upper="0.3" />
    <dynamics damping="5.0" friction="0.5" />
  </joint>
  <joint name="adaptation_mount" type="fixed">
    <parent link="drawer" />
    <child link="adaptation" />
    <origin xyz="-0.01 0.0 0.0" rpy="1.5707963267948963 -0.0 -1.5707963267948963" />
  </joint>
</robot>