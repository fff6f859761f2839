<?xml version='1.0' encoding='utf-8'?>
<robot name="wide_drawer">
  <link name="cabinet">
    <inertial>
      <origin xyz="0.00979204 0.0 0.107789" rpy="0.0 -0.0 0.0" />
      <mass value="20.0" />
      <inertia ixx="0.753654" ixy="0.0" ixz="-0.00630817" iyy="0.293233" iyz="0.0" izz="0.791837" />
    </inertial>
    <visual>
      <origin xyz="0.0 -0.2925 0.14" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.015 0.28" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.2925 0.14" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.015 0.28" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.1425 0.0 0.14" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.015 0.57 0.28" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.2675" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.57 0.025" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.075" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.57 0.15" />
      </geometry>
      <material name="cabinet_colour">
        <color rgba="0.75 0.65 0.5 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 -0.2925 0.14" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.015 0.28" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.2925 0.14" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.015 0.28" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.1425 0.0 0.14" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.015 0.57 0.28" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.2675" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.57 0.025" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.075" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.3 0.57 0.15" />
      </geometry>
    </collision>
  </link>
  <link name="drawer">
    <inertial>
      <origin xyz="0.097414 0.0 -0.0167693" rpy="0.0 -0.0 0.0" />
      <mass value="1.2" />
      <inertia ixx="0.0386852" ixy="0.0" ixz="0.000844811" iyy="0.0129808" iyz="0.0" izz="0.0497143" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.565 0.1" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.135 0.0 -0.041" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.555 0.008" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.135 -0.2735 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.008 0.08" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.135 0.2735 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.008 0.08" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.256 0.0 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.008 0.555 0.08" />
      </geometry>
      <material name="drawer_colour">
        <color rgba="0.85 0.8 0.7 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.565 0.1" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.135 0.0 -0.041" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.555 0.008" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.135 -0.2735 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.008 0.08" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.135 0.2735 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.008 0.08" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.256 0.0 -0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.008 0.555 0.08" />
      </geometry>
    </collision>
  </link>
  <link name="adaptation">
    <inertial>
      <origin xyz="5.421010862427522e-20 -1.1519648082658485e-19 0.017802072358541986" rpy="0.0 -0.0 0.0" />
      <mass value="0.008271845582582798" />
      <inertia ixx="1.479199938239782e-06" ixy="4.845415774943119e-19" ixz="1.3494501840323635e-22" iyy="1.5594880044677142e-06" iyz="2.727612074107969e-24" izz="4.947014026188363e-07" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_446a49ca981f0278.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.020014191269874575" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.016 0.016 0.04002838253974915" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.034 0.022 0.003" />
      </geometry>
    </collision>
  </link>
  <joint name="drawer_slide" type="prismatic">
    <parent link="cabinet" />
    <child link="drawer" />
    <origin xyz="-0.14 0.0 0.2025" rpy="0.0 -0.0 0.0" />
    <axis xyz="-1.0 0.0 0.0" />
    <limit effort="100.0" velocity="3.0" lower="0.0" upper="0.24" />
    <dynamics damping="5.0" friction="0.5" />
  </joint>
  <joint name="adaptation_mount" type="fixed">
    <parent link="drawer" />
    <child link="adaptation" />
    <origin xyz="-0.01 0.0 0.0" rpy="1.5707963267948963 -0.0 -1.5707963267948963" />
  </joint>
</robot>