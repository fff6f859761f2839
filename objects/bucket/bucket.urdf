<?xml version='1.0' encoding='utf-8'?>
<robot name="bucket">
  <link name="bucket">
    <inertial>
      <origin xyz="-5.78241e-18 -4.87891e-18 0.0987799" rpy="0 0 0" />
      <mass value="0.6" />
      <inertia ixx="0.0079267" ixy="4.06576e-20" ixz="1.6263e-19" iyy="0.0079267" iyz="-7.11508e-20" izz="0.00797419" />
    </inertial>
    <visual>
      <origin xyz="0 0 0.004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.125" length="0.008" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 0.004" rpy="0 0 0" />
      <geometry>
        <cylinder radius="0.125" length="0.008" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.122 0 0.129" rpy="0 0 0" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.122 0 0.129" rpy="0 0 0" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.116029 0.0377001 0.129" rpy="0 0 0.314159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.116029 0.0377001 0.129" rpy="0 0 0.314159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0987001 0.0717098 0.129" rpy="0 0 0.628319" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0987001 0.0717098 0.129" rpy="0 0 0.628319" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0717098 0.0987001 0.129" rpy="0 0 0.942478" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0717098 0.0987001 0.129" rpy="0 0 0.942478" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0377001 0.116029 0.129" rpy="0 0 1.25664" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0377001 0.116029 0.129" rpy="0 0 1.25664" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="7.47035e-18 0.122 0.129" rpy="0 0 1.5708" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="7.47035e-18 0.122 0.129" rpy="0 0 1.5708" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0377001 0.116029 0.129" rpy="0 0 1.88496" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0377001 0.116029 0.129" rpy="0 0 1.88496" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0717098 0.0987001 0.129" rpy="0 0 2.19911" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0717098 0.0987001 0.129" rpy="0 0 2.19911" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0987001 0.0717098 0.129" rpy="0 0 2.51327" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0987001 0.0717098 0.129" rpy="0 0 2.51327" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.116029 0.0377001 0.129" rpy="0 0 2.82743" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.116029 0.0377001 0.129" rpy="0 0 2.82743" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.122 1.49407e-17 0.129" rpy="0 0 3.14159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.122 1.49407e-17 0.129" rpy="0 0 3.14159" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.116029 -0.0377001 0.129" rpy="0 0 3.45575" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.116029 -0.0377001 0.129" rpy="0 0 3.45575" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0987001 -0.0717098 0.129" rpy="0 0 3.76991" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0987001 -0.0717098 0.129" rpy="0 0 3.76991" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0717098 -0.0987001 0.129" rpy="0 0 4.08407" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0717098 -0.0987001 0.129" rpy="0 0 4.08407" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0377001 -0.116029 0.129" rpy="0 0 4.39823" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0377001 -0.116029 0.129" rpy="0 0 4.39823" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-2.2411e-17 -0.122 0.129" rpy="0 0 4.71239" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-2.2411e-17 -0.122 0.129" rpy="0 0 4.71239" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0377001 -0.116029 0.129" rpy="0 0 5.02655" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0377001 -0.116029 0.129" rpy="0 0 5.02655" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0717098 -0.0987001 0.129" rpy="0 0 5.34071" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0717098 -0.0987001 0.129" rpy="0 0 5.34071" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0987001 -0.0717098 0.129" rpy="0 0 5.65487" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0987001 -0.0717098 0.129" rpy="0 0 5.65487" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.116029 -0.0377001 0.129" rpy="0 0 5.96903" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.116029 -0.0377001 0.129" rpy="0 0 5.96903" />
      <geometry>
        <box size="0.006 0.0424115 0.242" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.128 0.235" rpy="0 0 0" />
      <geometry>
        <box size="0.02 0.006 0.02" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <visual>
      <origin xyz="0 0.128 0.235" rpy="0 0 0" />
      <geometry>
        <box size="0.02 0.006 0.02" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
  </link>
  <link name="bail">
    <inertial>
      <origin xyz="0 0 0.0838221" rpy="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.000517292" ixy="0" ixz="0" iyy="8.30423e-05" iyz="4.06576e-20" izz="0.00043435" />
    </inertial>
    <visual>
      <origin xyz="0 0.12901 0.0227479" rpy="0.174533 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.12901 0.0227479" rpy="0.174533 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.113449 0.0655" rpy="0.523599 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.113449 0.0655" rpy="0.523599 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0842052 0.100352" rpy="0.872665 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.0842052 0.100352" rpy="0.872665 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0448046 0.1231" rpy="1.22173 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.0448046 0.1231" rpy="1.22173 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 8.02144e-18 0.131" rpy="1.5708 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 8.02144e-18 0.131" rpy="1.5708 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0448046 0.1231" rpy="1.91986 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.0448046 0.1231" rpy="1.91986 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0842052 0.100352" rpy="2.26893 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.0842052 0.100352" rpy="2.26893 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.113449 0.0655" rpy="2.61799 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.113449 0.0655" rpy="2.61799 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.12901 0.0227479" rpy="2.96706 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.12901 0.0227479" rpy="2.96706 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0501977" />
      </geometry>
    </collision>
  </link>
  <joint name="bail_pivot" type="revolute">
    <parent link="bucket" />
    <child link="bail" />
    <origin xyz="0 0 0.235" rpy="0 0 0" />
    <axis xyz="0 1 0" />
    <limit lower="-1.92" upper="1.92" effort="100" velocity="3" />
    <dynamics damping="0.01" friction="0" />
  </joint>
</robot>