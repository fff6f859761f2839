<?xml version='1.0' encoding='utf-8'?>
<robot name="lever">
  <link name="post">
    <inertial>
      <origin xyz="0.0 0.0 0.0745614" rpy="0.0 -0.0 0.0" />
      <mass value="10.0" />
      <inertia ixx="0.0877876" ixy="0.0" ixz="0.0" iyy="0.0877876" iyz="0.0" izz="0.0516754" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.125" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.08 0.08 0.25" />
      </geometry>
      <material name="post_colour">
        <color rgba="0.35 0.35 0.4 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.01" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.25 0.02" />
      </geometry>
      <material name="post_colour">
        <color rgba="0.35 0.35 0.4 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.125" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.08 0.08 0.25" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0 0.01" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.25 0.25 0.02" />
      </geometry>
    </collision>
  </link>
  <link name="lever">
    <inertial>
      <origin xyz="0.0 0.086574 0.0217754" rpy="0.0 -0.0 0.0" />
      <mass value="0.25" />
      <inertia ixx="0.00146522" ixy="0.0" ixz="0.0" iyy="8.65805e-05" iyz="-4.81491e-05" izz="0.00153048" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.025" length="0.03" />
      </geometry>
      <material name="lever_colour">
        <color rgba="0.8 0.15 0.1 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.115 0.024" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.065 0.23 0.012" />
      </geometry>
      <material name="lever_colour">
        <color rgba="0.8 0.15 0.1 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.025" length="0.03" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.115 0.024" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.065 0.23 0.012" />
      </geometry>
    </collision>
  </link>
  <link name="adaptation">
    <inertial>
      <origin xyz="7.182839392716467e-19 4.87890977618477e-19 0.007622760856053704" rpy="0.0 -0.0 0.0" />
      <mass value="0.004360649225413008" />
      <inertia ixx="2.8188140327195664e-07" ixy="5.336918423483327e-19" ixz="-9.012489294728442e-24" iyy="3.7030983049620196e-07" iyz="2.1977824771355321e-23" izz="3.1356074339491694e-07" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_10714d839be1e594.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.01" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.008" length="0.02" />
      </geometry>
    </collision>
    <collision name="adaptation_part1">
      <origin xyz="0.0 0.0 0.0015" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.034 0.022 0.003" />
      </geometry>
    </collision>
  </link>
  <joint name="lever_pivot" type="revolute">
    <parent link="post" />
    <child link="lever" />
    <origin xyz="0.0 0.0 0.25" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit effort="100.0" velocity="3.0" lower="0.0" upper="1.5708" />
    <dynamics damping="0.2" friction="0.0" />
  </joint>
  <joint name="adaptation_mount" type="fixed">
    <parent link="lever" />
    <child link="adaptation" />
    <origin xyz="0.0 0.18 0.03" rpy="0.0 -0.0 1.5707963267948963" />
  </joint>
</robot>