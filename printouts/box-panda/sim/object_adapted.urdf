<?xml version='1.0' encoding='utf-8'?>
<robot name="box">
  <link name="box">
    <inertial>
      <origin xyz="0.0 0.0 0.0584479" rpy="0.0 -0.0 0.0" />
      <mass value="5.0" />
      <inertia ixx="0.0287111" ixy="0.0" ixz="0.0" iyy="0.0203758" iyz="0.0" izz="0.0335825" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.05" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.17 0.22 0.1" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.072 0.0 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.2 0.09" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.072 0.0 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.2 0.09" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -0.097 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.138 0.006 0.09" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.097 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.138 0.006 0.09" />
      </geometry>
      <material name="box_colour">
        <color rgba="0.55 0.4 0.3 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.05" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.17 0.22 0.1" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.072 0.0 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.2 0.09" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.072 0.0 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.2 0.09" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -0.097 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.138 0.006 0.09" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.097 0.145" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.138 0.006 0.09" />
      </geometry>
    </collision>
  </link>
  <link name="lid">
    <inertial>
      <origin xyz="-0.075 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <mass value="0.15" />
      <inertia ixx="0.00050125" ixy="0.0" ixz="0.0" iyy="0.0002825" iyz="0.0" izz="0.00078125" />
    </inertial>
    <visual>
      <origin xyz="-0.075 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.15 0.2 0.01" />
      </geometry>
      <material name="lid_colour">
        <color rgba="0.7 0.55 0.4 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.075 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.15 0.2 0.01" />
      </geometry>
    </collision>
  </link>
  <link name="adaptation">
    <inertial>
      <origin xyz="-0.005355350698843147 4.494355128585287e-06 0.02199360263417852" rpy="0.0 -0.0 0.0" />
      <mass value="0.02786305317704676" />
      <inertia ixx="8.048297717018315e-06" ixy="1.8026823188844403e-09" ixz="-3.7998584740296412e-06" iyy="3.0906503902923896e-05" iyz="1.5347856135227496e-09" izz="2.4639850625710673e-05" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_eed6aa157f968f2d.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull0_8c40971e3d1bc6f0.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull1_0ed03df274c8208d.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part2">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull2_ab9d6b43cd0d3764.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part3">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull3_1a6b83b615e5c776.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part4">
      <origin xyz="-0.005273533284645435 8.708834648133213e-06 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.11402682809616713 0.02898953467607498 0.003" />
      </geometry>
    </collision>
  </link>
  <joint name="lid_hinge" type="revolute">
    <parent link="box" />
    <child link="lid" />
    <origin xyz="0.075 0.0 0.19" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit effort="100.0" velocity="3.0" lower="0.0" upper="1.9" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
  <joint name="adaptation_mount" type="fixed">
    <parent link="lid" />
    <child link="adaptation" />
    <origin xyz="-0.11499999999999999 0.0 0.01" rpy="0.0 -0.0 1.5707963267948963" />
  </joint>
</robot>