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
      <origin xyz="0.0007728070139181853 0.00017965707723399844 0.02507703040147903" rpy="0.0 -0.0 0.0" />
      <mass value="0.0490463227307894" />
      <inertia ixx="1.6259380886759617e-05" ixy="4.1608318154317597e-07" ixz="-5.4240953643989333e-08" iyy="1.6489290425437962e-05" iyz="8.193962381230737e-07" izz="1.4887641801581366e-05" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_3e0494a629266c0a.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull0_368133ae8cb4edf2.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <mesh filename="meshes/hull1_0618bd60531aa132.obj" />
      </geometry>
    </collision>
    <collision name="adaptation_part2">
      <origin xyz="0.0004831711256626754 0.00199199128523469 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.06922930144479886 0.039418870903551576 0.003" />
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