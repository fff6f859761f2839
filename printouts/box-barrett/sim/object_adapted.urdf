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
      <origin xyz="4.391018798566293e-18 -2.168404344971009e-19 0.031034392009365096" rpy="0.0 -0.0 0.0" />
      <mass value="0.021839197161240862" />
      <inertia ixx="1.4194049333755e-05" ixy="-1.0727696724087431e-15" ixz="3.672680003527154e-21" iyy="6.0706615494371085e-05" iyz="4.464030943513668e-22" izz="4.7069558545753126e-05" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_1202656d3f6020c1.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull0_e3ce84bdb0fb7ead.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull1_f5312c0c4cd6cff9.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part2">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull2_aa62f11dac21733e.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part3">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull3_e0421a9d480f6d9d.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part4">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull4_d069fcce22b2038b.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part5">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull5_3f4f12475ecf479f.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part6">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull6_7d0306424cd253ee.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part7">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull7_2115ad5caae1d817.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part8">
      <origin xyz="0.0 0.0 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.1617722149003043 0.017168796971440317 0.003" />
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