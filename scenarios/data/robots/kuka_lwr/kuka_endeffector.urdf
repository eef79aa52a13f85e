<?xml version="1.0"?>
<!-- fibtree's fixed-base KUKA LWR (KukaRobotTaskSpace): kuka_endeffector_mobile.urdf without its
     mobile base (the prismatic x, y and yaw joints and the base cylinder), so the arm base
     (calib_kuka_arm_base_link) is the root. Joint chain, limits and the primitive collision covers
     of the arm links are the mobile file's (see its comment for how they were measured and
     checked). State: q1..q7. The tool point kuka_arm_7_point is 1.229 above the arm base with all
     joints at 0. The arm base is fixed here, so its lower cylinder starts at the mesh's own bottom
     (z = 0, not 1 mm below as in the mobile file): the authors' floor (top at z = -0.001) then
     does not touch it, as it does not touch their mesh.
 -->
<robot name="kuka_lwr">
  <link name="calib_kuka_arm_base_link">
    <collision><origin xyz="0 0 0.0174" rpy="0 0 0"/><geometry><cylinder radius="0.081" length="0.0348"/></geometry></collision>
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
</robot>
