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
      <origin xyz="2.879912020664621e-19 1.0842021724855044e-19 0.020130158988890798" rpy="0.0 -0.0 0.0" />
      <mass value="0.010175396732233584" />
      <inertia ixx="2.33244999644383e-06" ixy="-1.962481558063883e-18" ixz="3.188568951961779e-23" iyy="2.4403219419651416e-06" iyz="3.112154445487749e-23" izz="6.819464276883112e-07" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_496132f2daf96fcc.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.02278284192085266" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.009518250584602357" length="0.04556568384170532" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.03703650116920471 0.025036501169204715 0.003" />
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