<?xml version="1.0"?>
<!-- fibtree's mobile KUKA LWR (MobileKukaRobot): the original's joint chain unchanged. x, y prismatic
     (+-1.5 unless the scenario sets limits) carry base_link_robot (cylinder r 0.25, length 0.1); a
     revolute yaw (+-3.1415) turns the arm base only; then kuka_arm_0..6_joint (q1..q7, offsets
     0.11, 0.2, 0.2, 0.2, 0.2, 0.19, 0.078 along z; axes z, -y, z, y, z, -y, z) and the fixed flange
     (0.026) and stick point (0.025) joints: the tool point (kuka_arm_7_point) is 1.229 above the arm
     base with all joints at 0. The loader puts the base frame at z = -0.2. State: x, y, yaw, q1..q7.
     Collision geometry: primitives in place of the authors' arm meshes (measured by
     scripts/check-coverings.py, which checks that they cover them); base cylinder, stick (cylinder
     r 0.01, l 0.05) and point (sphere r 0.01) are the original's primitives. Each primitive is the
     smallest enclosing cylinder (or the bounding box) of the mesh in a slab of the link + 1 mm.
     - calib_kuka_arm_base_link: arm_base.stl, x, y [-0.080, 0.080], z [0, 0.1185] (tapers to r 0.060
       at the top): 2 cylinders along z (r 0.081 below z 0.03, r 0.072 above).
     - kuka_arm_1/3_link: arm_segment_a.stl (yaw pi on link 1), x [-0.062, 0.062], y [-0.061, 0.116]
       (link 3: [-0.116, 0.061]), z [0.0085, 0.2605]: a tube along z bending towards +-y into the
       housing of the next joint. 4 cylinders along z (slabs cut at z 0.05, 0.08, 0.11, 0.15, r 0.059
       to 0.069, their axes following the bend) and 1 cylinder along y over the housing (z > 0.15).
     - kuka_arm_2/4_link: arm_segment_b.stl at +0.2 z, rpy (pi, 0, pi) / (0, pi, pi),
       x [-0.062, 0.062], y [-0.116, 0.061] (link 4: [-0.061, 0.116]), z [-0.0605, 0.2085]: the same
       shape upside down. 1 cylinder along y over the housing (z < 0.05), 4 cylinders along z (cuts at
       0.09, 0.12, 0.15).
     - kuka_arm_5_link: arm_segment_last.stl (yaw pi), x [-0.063, 0.063], y [-0.061, 0.087],
       z [0.0085, 0.2506]: a tube and a one-sided bracket for the wrist. 1 cylinder along z (z < 0.08),
       4 boxes over the slanted bracket (cuts at 0.1, 0.12, 0.14, 0.19), 1 cylinder along y over its
       rounded top.
     - kuka_arm_6_link: arm_wrist.stl (yaw pi), x [-0.071, 0.071], y [-0.080, 0.046],
       z [-0.071, 0.059]: 1 cylinder along y (z < 0.035) and 1 box (the flat top).
     - kuka_arm_7_link: arm_flanche.stl (yaw pi), a cone r 0.040 to 0.030, z [-0.02, 0]: 1 cylinder.
     Overshoot over the meshes' bounds: at most 1.4 cm (the wrist's y cylinder), 0.95 cm on the
     segments, 1 mm elsewhere. A primitive's surface lies at most 4.0 cm from the mesh on the arm
     links (95 % within 3.4 cm), mostly the caps over the meshes' open ends; 7.5 cm on the arm base,
     an open tube whose caps the measure counts.
 -->
<robot name="kuka_lwr">
  <link name="world"/>
  <link name="empty_link_x"/>
  <link name="base_link_robot">
    <collision><origin rpy="0 0 0" xyz="0 0 0"/><geometry><cylinder radius="0.25" length="0.1"/></geometry></collision>
  </link>
  <link name="calib_kuka_arm_base_link">
    <collision><origin xyz="0 0 0.0169" rpy="0 0 0"/><geometry><cylinder radius="0.081" length="0.0358"/></geometry></collision>
    <collision><origin xyz="0 0 0.0724" rpy="0 0 0"/><geometry><cylinder radius="0.072" length="0.0942"/></geometry></collision>
  </link>
  <link name="kuka_arm_1_link">
    <collision><origin xyz="0.0006 0.0023 0.0312" rpy="0 0 0"/><geometry><cylinder radius="0.0639" length="0.0475"/></geometry></collision>
    <collision><origin xyz="0.0004 0.0076 0.065" rpy="0 0 0"/><geometry><cylinder radius="0.0668" length="0.0399"/></geometry></collision>
    <collision><origin xyz="-0.0007 0.0205 0.095" rpy="0 0 0"/><geometry><cylinder radius="0.066" length="0.04"/></geometry></collision>
    <collision><origin xyz="0 0.0392 0.13" rpy="0 0 0"/><geometry><cylinder radius="0.0619" length="0.05"/></geometry></collision>
    <collision><origin xyz="0 0.0537 0.19" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0715" length="0.1264"/></geometry></collision>
  </link>
  <link name="kuka_arm_2_link">
    <collision><origin xyz="0 -0.0622 0.01" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0715" length="0.1094"/></geometry></collision>
    <collision><origin xyz="0 -0.0433 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.0584" length="0.05"/></geometry></collision>
    <collision><origin xyz="-0.0007 -0.0205 0.105" rpy="0 0 0"/><geometry><cylinder radius="0.066" length="0.04"/></geometry></collision>
    <collision><origin xyz="0.0004 -0.0076 0.135" rpy="0 0 0"/><geometry><cylinder radius="0.0668" length="0.0399"/></geometry></collision>
    <collision><origin xyz="0.0006 -0.0023 0.1773" rpy="0 0 0"/><geometry><cylinder radius="0.0639" length="0.0645"/></geometry></collision>
  </link>
  <link name="kuka_arm_3_link">
    <collision><origin xyz="-0.0006 -0.0023 0.0312" rpy="0 0 0"/><geometry><cylinder radius="0.0639" length="0.0475"/></geometry></collision>
    <collision><origin xyz="-0.0004 -0.0076 0.065" rpy="0 0 0"/><geometry><cylinder radius="0.0668" length="0.0399"/></geometry></collision>
    <collision><origin xyz="0.0007 -0.0205 0.095" rpy="0 0 0"/><geometry><cylinder radius="0.066" length="0.04"/></geometry></collision>
    <collision><origin xyz="0 -0.0392 0.13" rpy="0 0 0"/><geometry><cylinder radius="0.0619" length="0.05"/></geometry></collision>
    <collision><origin xyz="0 -0.0537 0.19" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0715" length="0.1264"/></geometry></collision>
  </link>
  <link name="kuka_arm_4_link">
    <collision><origin xyz="0 0.0622 0.01" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0715" length="0.1094"/></geometry></collision>
    <collision><origin xyz="0 0.0433 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.0584" length="0.05"/></geometry></collision>
    <collision><origin xyz="0.0007 0.0205 0.105" rpy="0 0 0"/><geometry><cylinder radius="0.066" length="0.04"/></geometry></collision>
    <collision><origin xyz="-0.0004 0.0076 0.135" rpy="0 0 0"/><geometry><cylinder radius="0.0668" length="0.0399"/></geometry></collision>
    <collision><origin xyz="-0.0006 0.0023 0.1773" rpy="0 0 0"/><geometry><cylinder radius="0.0639" length="0.0645"/></geometry></collision>
  </link>
  <link name="kuka_arm_5_link">
    <collision><origin xyz="0.0004 0.0042 0.0462" rpy="0 0 0"/><geometry><cylinder radius="0.0658" length="0.0775"/></geometry></collision>
    <collision><origin xyz="0 0.0161 0.09" rpy="0 0 0"/><geometry><box size="0.1258 0.1139 0.03"/></geometry></collision>
    <collision><origin xyz="0 0.0349 0.11" rpy="0 0 0"/><geometry><box size="0.1227 0.0868 0.03"/></geometry></collision>
    <collision><origin xyz="0 0.0506 0.13" rpy="0 0 0"/><geometry><box size="0.1187 0.0644 0.03"/></geometry></collision>
    <collision><origin xyz="0 0.0617 0.165" rpy="0 0 0"/><geometry><box size="0.1231 0.0522 0.06"/></geometry></collision>
    <collision><origin xyz="0 0.0658 0.19" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0616" length="0.0429"/></geometry></collision>
  </link>
  <link name="kuka_arm_6_link">
    <collision><origin xyz="0 -0.0171 0.0003" rpy="1.5708 0 0"/><geometry><cylinder radius="0.0723" length="0.127"/></geometry></collision>
    <collision><origin xyz="0.0002 -0.0116 0.045" rpy="0 0 0"/><geometry><box size="0.129 0.1166 0.03"/></geometry></collision>
  </link>
  <link name="kuka_arm_7_link">
    <collision><origin xyz="0 0 -0.01" rpy="0 0 0"/><geometry><cylinder radius="0.041" length="0.022"/></geometry></collision>
  </link>
  <link name="kuka_arm_7_stick">
    <collision><origin rpy="0 0 3.14159265359" xyz="0 0 0"/><geometry><cylinder radius="0.01" length="0.05"/></geometry></collision>
  </link>
  <link name="kuka_arm_7_point">
    <collision><origin rpy="0 0 0" xyz="0 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="kuka_arm_0_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.11"/><axis xyz="0 0 1"/>
    <limit effort="204" lower="-2.96705972839" upper="2.96705972839" velocity="1.91986217719"/>
    <parent link="calib_kuka_arm_base_link"/><child link="kuka_arm_1_link"/>
  </joint>
  <joint name="kuka_arm_1_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.20"/><axis xyz="0 -1 0"/>
    <limit effort="306" lower="-1.57079632679" upper="1.57079632679" velocity="1.91986217719"/>
    <parent link="kuka_arm_1_link"/><child link="kuka_arm_2_link"/>
  </joint>
  <joint name="kuka_arm_2_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.20"/><axis xyz="0 0 1"/>
    <limit effort="204" lower="-2.96705972839" upper="2.96705972839" velocity="2.26892802759"/>
    <parent link="kuka_arm_2_link"/><child link="kuka_arm_3_link"/>
  </joint>
  <joint name="kuka_arm_3_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.20"/><axis xyz="0 1 0"/>
    <limit effort="306" lower="-2.09439510239" upper="2.09439510239" velocity="2.26892802759"/>
    <parent link="kuka_arm_3_link"/><child link="kuka_arm_4_link"/>
  </joint>
  <joint name="kuka_arm_4_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.20"/><axis xyz="0 0 1"/>
    <limit effort="204" lower="-2.96705972839" upper="2.96705972839" velocity="2.26892802759"/>
    <parent link="kuka_arm_4_link"/><child link="kuka_arm_5_link"/>
  </joint>
  <joint name="kuka_arm_5_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.19"/><axis xyz="0 -1 0"/>
    <limit effort="306" lower="-1.49439510239" upper="1.70439510239" velocity="3.14159265359"/>
    <parent link="kuka_arm_5_link"/><child link="kuka_arm_6_link"/>
  </joint>
  <joint name="kuka_arm_6_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.078"/><axis xyz="0 0 1"/>
    <limit effort="204" lower="-2.96705972839" upper="2.96705972839" velocity="3.14159265359"/>
    <parent link="kuka_arm_6_link"/><child link="kuka_arm_7_link"/>
  </joint>
  <joint name="kuka_flanch_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.026"/>
    <parent link="kuka_arm_7_link"/><child link="kuka_arm_7_stick"/>
  </joint>
  <joint name="stick_point_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.025"/>
    <parent link="kuka_arm_7_stick"/><child link="kuka_arm_7_point"/>
  </joint>
  <joint name="joint_translation_x" type="prismatic">
    <origin xyz="-0.0 -0.0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <parent link="world"/><child link="empty_link_x"/>
    <limit effort="1" lower="-1.5" upper="1.5" velocity="1"/>
  </joint>
  <joint name="joint_translation_y" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <parent link="empty_link_x"/><child link="base_link_robot"/>
    <limit effort="1" lower="-1.5" upper="1.5" velocity="1"/>
  </joint>
  <joint name="joint_translation_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="base_link_robot"/><child link="calib_kuka_arm_base_link"/>
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="1"/>
  </joint>
</robot>
