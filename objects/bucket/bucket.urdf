<?xml version='1.0' encoding='utf-8'?>
<robot name="bucket">
  <link name="bucket">
    <inertial>
      <origin xyz="-5.78241e-18 -3.61401e-19 0.0964623" rpy="0 0 0" />
      <mass value="0.6" />
      <inertia ixx="0.00797183" ixy="1.89735e-19" ixz="1.21973e-19" iyy="0.00797183" iyz="-2.37169e-20" izz="0.00799982" />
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
      <origin xyz="0.122 0 0.125" rpy="0 0 0" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.122 0 0.125" rpy="0 0 0" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.116029 0.0377001 0.125" rpy="0 0 0.314159" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.116029 0.0377001 0.125" rpy="0 0 0.314159" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0987001 0.0717098 0.125" rpy="0 0 0.628319" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0987001 0.0717098 0.125" rpy="0 0 0.628319" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0717098 0.0987001 0.125" rpy="0 0 0.942478" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0717098 0.0987001 0.125" rpy="0 0 0.942478" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0377001 0.116029 0.125" rpy="0 0 1.25664" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0377001 0.116029 0.125" rpy="0 0 1.25664" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="7.47035e-18 0.122 0.125" rpy="0 0 1.5708" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="7.47035e-18 0.122 0.125" rpy="0 0 1.5708" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0377001 0.116029 0.125" rpy="0 0 1.88496" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0377001 0.116029 0.125" rpy="0 0 1.88496" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0717098 0.0987001 0.125" rpy="0 0 2.19911" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0717098 0.0987001 0.125" rpy="0 0 2.19911" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0987001 0.0717098 0.125" rpy="0 0 2.51327" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0987001 0.0717098 0.125" rpy="0 0 2.51327" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.116029 0.0377001 0.125" rpy="0 0 2.82743" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.116029 0.0377001 0.125" rpy="0 0 2.82743" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.122 1.49407e-17 0.125" rpy="0 0 3.14159" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.122 1.49407e-17 0.125" rpy="0 0 3.14159" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.116029 -0.0377001 0.125" rpy="0 0 3.45575" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.116029 -0.0377001 0.125" rpy="0 0 3.45575" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0987001 -0.0717098 0.125" rpy="0 0 3.76991" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0987001 -0.0717098 0.125" rpy="0 0 3.76991" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0717098 -0.0987001 0.125" rpy="0 0 4.08407" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0717098 -0.0987001 0.125" rpy="0 0 4.08407" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-0.0377001 -0.116029 0.125" rpy="0 0 4.39823" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0377001 -0.116029 0.125" rpy="0 0 4.39823" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="-2.2411e-17 -0.122 0.125" rpy="0 0 4.71239" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="-2.2411e-17 -0.122 0.125" rpy="0 0 4.71239" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0377001 -0.116029 0.125" rpy="0 0 5.02655" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0377001 -0.116029 0.125" rpy="0 0 5.02655" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0717098 -0.0987001 0.125" rpy="0 0 5.34071" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0717098 -0.0987001 0.125" rpy="0 0 5.34071" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.0987001 -0.0717098 0.125" rpy="0 0 5.65487" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.0987001 -0.0717098 0.125" rpy="0 0 5.65487" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.116029 -0.0377001 0.125" rpy="0 0 5.96903" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
      </geometry>
      <material name="bucket_colour">
        <color rgba="0.25 0.45 0.8 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.116029 -0.0377001 0.125" rpy="0 0 5.96903" />
      <geometry>
        <box size="0.006 0.0424115 0.25" />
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
      <origin xyz="0 5.42101e-18 0.0830469" rpy="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.000507134" ixy="0" ixz="0" iyy="8.1197e-05" iyz="3.38813e-20" izz="0.000426037" />
    </inertial>
    <visual>
      <origin xyz="0 0.129358 0.0145751" rpy="0.1122 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.129358 0.0145751" rpy="0.1122 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.122871 0.0429945" rpy="0.336599 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.122871 0.0429945" rpy="0.336599 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.110223 0.069258" rpy="0.560999 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.110223 0.069258" rpy="0.560999 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0920485 0.0920485" rpy="0.785398 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.0920485 0.0920485" rpy="0.785398 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.069258 0.110223" rpy="1.0098 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.069258 0.110223" rpy="1.0098 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0429945 0.122871" rpy="1.2342 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.0429945 0.122871" rpy="1.2342 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0145751 0.129358" rpy="1.4586 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0.0145751 0.129358" rpy="1.4586 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0145751 0.129358" rpy="1.683 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.0145751 0.129358" rpy="1.683 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0429945 0.122871" rpy="1.9074 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.0429945 0.122871" rpy="1.9074 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.069258 0.110223" rpy="2.1318 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.069258 0.110223" rpy="2.1318 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0920485 0.0920485" rpy="2.35619 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.0920485 0.0920485" rpy="2.35619 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.110223 0.069258" rpy="2.58059 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.110223 0.069258" rpy="2.58059 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.122871 0.0429945" rpy="2.80499 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.122871 0.0429945" rpy="2.80499 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.129358 0.0145751" rpy="3.02939 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
      </geometry>
      <material name="bail_colour">
        <color rgba="0.6 0.6 0.6 1" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 -0.129358 0.0145751" rpy="3.02939 0 0" />
      <geometry>
        <cylinder radius="0.002" length="0.0333347" />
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