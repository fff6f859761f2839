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
  <joint name="lid_hinge" type="revolute">
    <parent link="box" />
    <child link="lid" />
    <origin xyz="0.075 0.0 0.19" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit effort="100.0" velocity="3.0" lower="0.0" upper="1.9" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
</robot>