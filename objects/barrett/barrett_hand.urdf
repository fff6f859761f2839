<?xml version='1.0' encoding='utf-8'?>
<robot name="barrett_hand">
  <link name="palm">
    <inertial>
      <origin xyz="0.0 0.0 0.04" rpy="0.0 -0.0 0.0" />
      <mass value="0.8" />
      <inertia ixx="0.000831667" ixy="0.0" ixz="0.0" iyy="0.000831667" iyz="0.0" izz="0.00081" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.04" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.045" length="0.08" />
      </geometry>
      <material name="palm_colour">
        <color rgba="0.2 0.2 0.22 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.04" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.045" length="0.08" />
      </geometry>
    </collision>
  </link>
  <link name="f1_knuckle">
    <inertial>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <mass value="0.02" />
      <inertia ixx="8.33333e-07" ixy="0.0" ixz="0.0" iyy="8.33333e-07" iyz="0.0" izz="1.33333e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.01" />
      </geometry>
      <material name="f1_knuckle_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.01" />
      </geometry>
    </collision>
  </link>
  <link name="f1_proximal">
    <inertial>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <mass value="0.08" />
      <inertia ixx="3.53333e-05" ixy="0.0" ixz="0.0" iyy="3.53333e-05" iyz="0.0" izz="5.33333e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.07" />
      </geometry>
      <material name="f1_proximal_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.07" />
      </geometry>
    </collision>
  </link>
  <link name="f1_distal">
    <inertial>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <mass value="0.05" />
      <inertia ixx="1.44167e-05" ixy="0.0" ixz="0.0" iyy="1.44167e-05" iyz="0.0" izz="2.7e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.018 0.018 0.056" />
      </geometry>
      <material name="f1_distal_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.018 0.018 0.056" />
      </geometry>
    </collision>
  </link>
  <link name="f2_knuckle">
    <inertial>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <mass value="0.02" />
      <inertia ixx="8.33333e-07" ixy="0.0" ixz="0.0" iyy="8.33333e-07" iyz="0.0" izz="1.33333e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.01" />
      </geometry>
      <material name="f2_knuckle_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.01" />
      </geometry>
    </collision>
  </link>
  <link name="f2_proximal">
    <inertial>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <mass value="0.08" />
      <inertia ixx="3.53333e-05" ixy="0.0" ixz="0.0" iyy="3.53333e-05" iyz="0.0" izz="5.33333e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.07" />
      </geometry>
      <material name="f2_proximal_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.07" />
      </geometry>
    </collision>
  </link>
  <link name="f2_distal">
    <inertial>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <mass value="0.05" />
      <inertia ixx="1.44167e-05" ixy="0.0" ixz="0.0" iyy="1.44167e-05" iyz="0.0" izz="2.7e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.018 0.018 0.056" />
      </geometry>
      <material name="f2_distal_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.018 0.018 0.056" />
      </geometry>
    </collision>
  </link>
  <link name="f3_knuckle">
    <inertial>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <mass value="0.02" />
      <inertia ixx="8.33333e-07" ixy="0.0" ixz="0.0" iyy="8.33333e-07" iyz="0.0" izz="1.33333e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.01" />
      </geometry>
      <material name="f3_knuckle_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.005" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.01" />
      </geometry>
    </collision>
  </link>
  <link name="f3_proximal">
    <inertial>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <mass value="0.08" />
      <inertia ixx="3.53333e-05" ixy="0.0" ixz="0.0" iyy="3.53333e-05" iyz="0.0" izz="5.33333e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.07" />
      </geometry>
      <material name="f3_proximal_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.035" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.02 0.07" />
      </geometry>
    </collision>
  </link>
  <link name="f3_distal">
    <inertial>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <mass value="0.05" />
      <inertia ixx="1.44167e-05" ixy="0.0" ixz="0.0" iyy="1.44167e-05" iyz="0.0" izz="2.7e-06" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.018 0.018 0.056" />
      </geometry>
      <material name="f3_distal_colour">
        <color rgba="0.35 0.35 0.38 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.028" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.018 0.018 0.056" />
      </geometry>
    </collision>
  </link>
  <joint name="f1_spread" type="revolute">
    <parent link="palm" />
    <child link="f1_knuckle" />
    <origin xyz="0.025 -0.04 0.08" rpy="0.0 -0.0 3.14159" />
    <axis xyz="0.0 0.0 1.0" />
    <limit effort="5.0" velocity="3.0" lower="0.0" upper="3.14159" />
    <dynamics damping="0.1" friction="0.0" />
  </joint>
  <joint name="f1_flex" type="revolute">
    <parent link="f1_knuckle" />
    <child link="f1_proximal" />
    <origin xyz="0.0 0.0 0.01" rpy="0.0 -0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit effort="10.0" velocity="3.0" lower="0.0" upper="2.44346" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
  <joint name="f1_tip" type="revolute">
    <parent link="f1_proximal" />
    <child link="f1_distal" />
    <origin xyz="0.0 0.0 0.07" rpy="0.0 -0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit effort="5.0" velocity="3.0" lower="0.0" upper="0.837758" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
  <joint name="f2_spread" type="revolute">
    <parent link="palm" />
    <child link="f2_knuckle" />
    <origin xyz="-0.025 -0.04 0.08" rpy="0.0 -0.0 3.14159" />
    <axis xyz="0.0 0.0 1.0" />
    <limit effort="5.0" velocity="3.0" lower="0.0" upper="3.14159" />
    <dynamics damping="0.1" friction="0.0" />
  </joint>
  <joint name="f2_flex" type="revolute">
    <parent link="f2_knuckle" />
    <child link="f2_proximal" />
    <origin xyz="0.0 0.0 0.01" rpy="0.0 -0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit effort="10.0" velocity="3.0" lower="0.0" upper="2.44346" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
  <joint name="f2_tip" type="revolute">
    <parent link="f2_proximal" />
    <child link="f2_distal" />
    <origin xyz="0.0 0.0 0.07" rpy="0.0 -0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit effort="5.0" velocity="3.0" lower="0.0" upper="0.837758" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
  <joint name="f3_spread" type="fixed">
    <parent link="palm" />
    <child link="f3_knuckle" />
    <origin xyz="0.0 0.04 0.08" rpy="0.0 -0.0 0.0" />
  </joint>
  <joint name="f3_flex" type="revolute">
    <parent link="f3_knuckle" />
    <child link="f3_proximal" />
    <origin xyz="0.0 0.0 0.01" rpy="0.0 -0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit effort="10.0" velocity="3.0" lower="0.0" upper="2.44346" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
  <joint name="f3_tip" type="revolute">
    <parent link="f3_proximal" />
    <child link="f3_distal" />
    <origin xyz="0.0 0.0 0.07" rpy="0.0 -0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit effort="5.0" velocity="3.0" lower="0.0" upper="0.837758" />
    <dynamics damping="0.05" friction="0.0" />
  </joint>
</robot>