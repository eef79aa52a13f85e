<?xml version="1.0"?>
<!-- fibtree's drone (Drone): x, y, z prismatic, then roll (x), pitch (y), yaw (z) revolute, as in the
     original (the scenario cuts roll and pitch to [-0.57, 0.57]; x, y, z bounds come from the
     scenario, +-10 here).
     Collision geometry: primitives in place of the authors' mesh (measured by
     scripts/check-coverings.py, which checks that they cover it).
     - base_link: dddk2.stl (scale 1): x [-0.0754, 0.0945], y [-0.1502, 0.1496], z [-0.0952, 0.0419]
       (0.170 x 0.300 x 0.137): two rails along y on top, a frame and a body in the middle, four
       legs. Ten boxes, each the mesh's bounds in its region + 1 mm: top (z > 0.015) west rail,
       east rail, body; middle (-0.03 < z < 0.015) west and east side frames, body; the four legs
       (z < -0.03). Overshoot: 1 mm over the mesh's bounds; a box surface lies at most 4.3 cm from
       the mesh (95 % within 3.3 cm): the boxes fill the open frame between rails and struts.
 -->
<robot name="drone">
  <link name="world"/>
  <link name="empty_link_x"/>
  <link name="empty_link_y"/>
  <link name="empty_link_z"/>
  <link name="empty_link_roll"/>
  <link name="empty_link_pitch"/>
  <link name="base_link">
    <collision><origin xyz="-0.0606 -0.0003 0.0266" rpy="0 0 0"/><geometry><box size="0.0251 0.3018 0.0327"/></geometry></collision>
    <collision><origin xyz="0.0655 -0.0003 0.0265" rpy="0 0 0"/><geometry><box size="0.0391 0.3018 0.0329"/></geometry></collision>
    <collision><origin xyz="0.0187 -0.0003 0.0213" rpy="0 0 0"/><geometry><box size="0.0726 0.1 0.0226"/></geometry></collision>
    <collision><origin xyz="-0.0532 -0.0003 -0.0085" rpy="0 0 0"/><geometry><box size="0.0464 0.2028 0.0529"/></geometry></collision>
    <collision><origin xyz="0.0678 -0.0003 -0.0076" rpy="0 0 0"/><geometry><box size="0.0555 0.2119 0.0547"/></geometry></collision>
    <collision><origin xyz="0.005 -0.0003 -0.0024" rpy="0 0 0"/><geometry><box size="0.09 0.1135 0.0448"/></geometry></collision>
    <collision><origin xyz="-0.0544 -0.0787 -0.0607" rpy="0 0 0"/><geometry><box size="0.024 0.0395 0.0711"/></geometry></collision>
    <collision><origin xyz="-0.0544 0.0778 -0.0607" rpy="0 0 0"/><geometry><box size="0.0237 0.0399 0.0711"/></geometry></collision>
    <collision><origin xyz="0.0655 -0.0775 -0.0607" rpy="0 0 0"/><geometry><box size="0.0271 0.0396 0.0711"/></geometry></collision>
    <collision><origin xyz="0.0654 0.077 -0.0607" rpy="0 0 0"/><geometry><box size="0.027 0.0396 0.0711"/></geometry></collision>
  </link>
  <joint name="joint_translation_x" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <parent link="world"/><child link="empty_link_x"/>
    <limit effort="1" lower="-10.0" upper="10.0" velocity="1"/>
  </joint>
  <joint name="joint_translation_y" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <parent link="empty_link_x"/><child link="empty_link_y"/>
    <limit effort="1" lower="-10.0" upper="10.0" velocity="1"/>
  </joint>
  <joint name="joint_translation_z" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="empty_link_y"/><child link="empty_link_z"/>
    <limit effort="1" lower="-10.0" upper="10.0" velocity="1"/>
  </joint>
  <joint name="joint_translation_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <parent link="empty_link_z"/><child link="empty_link_roll"/>
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="1"/>
  </joint>
  <joint name="joint_translation_pitch" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <parent link="empty_link_roll"/><child link="empty_link_pitch"/>
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="1"/>
  </joint>
  <joint name="joint_translation_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="empty_link_pitch"/><child link="base_link"/>
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="1"/>
  </joint>
</robot>
