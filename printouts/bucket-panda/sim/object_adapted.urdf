<?xml version='1.0' encoding='utf-8'?>
<robot name="bucket">
  <link name="bucket">
    <inertial>
      <origin xyz="-5.78241e-18 -4.87891e-18 0.0987799" rpy="0.0 -0.0 0.0" />
      <mass value="0.6" />
      <inertia ixx="0.0079267" ixy="4.06576e-20" ixz="1.6263e-19" iyy="0.0079267" iyz="-7.11508e-20" izz="0.00797419" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.004" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.125" length="0.008" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.122 0.0 0.129" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.116029 0.0377001 0.129" rpy="0.0 -0.0 0.314159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0987001 0.0717098 0.129" rpy="0.0 -0.0 0.628319" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0717098 0.0987001 0.129" rpy="0.0 -0.0 0.942478" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0377001 0.116029 0.129" rpy="0.0 -0.0 1.25664" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="7.47035e-18 0.122 0.129" rpy="0.0 -0.0 1.5708" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.0377001 0.116029 0.129" rpy="0.0 -0.0 1.88496" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.0717098 0.0987001 0.129" rpy="0.0 -0.0 2.19911" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.0987001 0.0717098 0.129" rpy="0.0 -0.0 2.51327" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.116029 0.0377001 0.129" rpy="0.0 -0.0 2.82743" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.122 1.49407e-17 0.129" rpy="0.0 -0.0 3.14159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.116029 -0.0377001 0.129" rpy="0.0 -0.0 -2.827435307179586" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.0987001 -0.0717098 0.129" rpy="0.0 -0.0 -2.513275307179587" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.0717098 -0.0987001 0.129" rpy="0.0 -0.0 -2.199115307179587" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-0.0377001 -0.116029 0.129" rpy="0.0 -0.0 -1.8849553071795866" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="-2.2411e-17 -0.122 0.129" rpy="0.0 -0.0 -1.5707953071795864" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0377001 -0.116029 0.129" rpy="0.0 -0.0 -1.2566353071795862" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0717098 -0.0987001 0.129" rpy="0.0 -0.0 -0.9424753071795868" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0987001 -0.0717098 0.129" rpy="0.0 -0.0 -0.6283153071795866" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.116029 -0.0377001 0.129" rpy="0.0 -0.0 -0.31415530717958645" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -0.128 0.235" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.006 0.02" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.128 0.235" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.02 0.006 0.02" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.004" rpy="0.0 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.125" length="0.008" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.122 0.0 0.129" rpy="0.0 -0.0 0.0" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.116029 0.0377001 0.129" rpy="0.0 -0.0 0.314159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0987001 0.0717098 0.129" rpy="0.0 -0.0 0.628319" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0717098 0.0987001 0.129" rpy="0.0 -0.0 0.942478" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0377001 0.116029 0.129" rpy="0.0 -0.0 1.25664" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="7.47035e-18 0.122 0.129" rpy="0.0 -0.0 1.5708" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0377001 0.116029 0.129" rpy="0.0 -0.0 1.88496" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0717098 0.0987001 0.129" rpy="0.0 -0.0 2.19911" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0987001 0.0717098 0.129" rpy="0.0 -0.0 2.51327" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.116029 0.0377001 0.129" rpy="0.0 -0.0 2.82743" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.122 1.49407e-17 0.129" rpy="0.0 -0.0 3.14159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.116029 -0.0377001 0.129" rpy="0.0 -0.0 -2.827435307179586" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0987001 -0.0717098 0.129" rpy="0.0 -0.0 -2.513275307179587" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0717098 -0.0987001 0.129" rpy="0.0 -0.0 -2.199115307179587" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0377001 -0.116029 0.129" rpy="0.0 -0.0 -1.8849553071795866" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-2.2411e-17 -0.122 0.129" rpy="0.0 -0.0 -1.5707953071795864" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0377001 -0.116029 0.129" rpy="0.0 -0.0 -1.2566353071795862" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0717098 -0.0987001 0.129" rpy="0.0 -0.0 -0.9424753071795868" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0987001 -0.0717098 0.129" rpy="0.0 -0.0 -0.6283153071795866" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.116029 -0.0377001 0.129" rpy="0.0 -0.0 -0.31415530717958645" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
  </link>
  <link name="bail">
    <inertial>
      <origin xyz="0.0 2.1684e-18 0.0842255" rpy="0.0 -0.0 0.0" />
      <mass value="0.05" />
      <inertia ixx="0.000515172" ixy="0.0" ixz="0.0" iyy="8.3057e-05" iyz="2.03288e-20" izz="0.000432215" />
    </inertial>
    <visual>
      <origin xyz="0.0 0.128353 0.0262034" rpy="0.201384 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.107811 0.0744165" rpy="0.604152 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.070015 0.11072" rpy="1.00692 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 0.0313504 0.127193" rpy="1.32914 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0358126" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -7.59107e-18 0.131" rpy="1.5708 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0358126" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -0.0313504 0.127193" rpy="1.81246 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0358126" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -0.070015 0.11072" rpy="2.13467 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -0.107811 0.0744165" rpy="2.53744 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <visual>
      <origin xyz="0.0 -0.128353 0.0262034" rpy="2.94021 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0 0.128353 0.0262034" rpy="0.201384 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.107811 0.0744165" rpy="0.604152 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.070015 0.11072" rpy="1.00692 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 0.0313504 0.127193" rpy="1.32914 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0358126" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -7.59107e-18 0.131" rpy="1.5708 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0358126" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -0.0313504 0.127193" rpy="1.81246 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0358126" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -0.070015 0.11072" rpy="2.13467 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -0.107811 0.0744165" rpy="2.53744 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0 -0.128353 0.0262034" rpy="2.94021 -0.0 0.0" />
      <geometry>
        <cylinder radius="0.002" length="0.0574877" />
      </geometry>
    </collision>
  </link>
  <link name="adaptation">
    <inertial>
      <origin xyz="8.564452822789859e-19 1.6263032587282567e-19 0.0" rpy="0.0 -0.0 0.0" />
      <mass value="0.0074828504870727225" />
      <inertia ixx="2.5880254512711374e-07" ixy="4.9256256687240985e-25" ixz="1.7434384756185895e-23" iyy="2.0806775275114607e-06" iyz="-0.0" izz="2.0806775275114607e-06" />
    </inertial>
    <visual name="adaptation_visual">
      <geometry>
        <mesh filename="meshes/adaptation_c23ceb25c2042586.obj" />
      </geometry>
      <material name="adaptation_pla">
        <color rgba="0.95 0.75 0.1 1.0" />
      </material>
    </visual>
    <collision name="adaptation_part0">
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948963 0.0" />
      <geometry>
        <cylinder radius="0.008" length="0.05593922853469849" />
      </geometry>
    </collision>
  </link>
  <joint name="bail_pivot" type="revolute">
    <parent link="bucket" />
    <child link="bail" />
    <origin xyz="0.0 0.0 0.235" rpy="0.0 -0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit effort="100.0" velocity="3.0" lower="-1.92" upper="1.92" />
    <dynamics damping="0.01" friction="0.0" />
  </joint>
  <joint name="adaptation_mount" type="fixed">
    <parent link="bail" />
    <child link="adaptation" />
    <origin xyz="0.0 0.0 0.131" rpy="0.0 -0.0 1.5707963267948963" />
  </joint>
</robot>