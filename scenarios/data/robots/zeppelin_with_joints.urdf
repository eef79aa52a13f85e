<?xml version="1.0"?>
<!-- fibtree's airship (ZeppelinRobot): x, y, z prismatic, then yaw (z), pitch (y), roll (x) revolute, as
     in the original; the roll joint's origin pitches the body by -1.75 rad, so its long axis lies
     almost along x. The planner drives x, y, z, yaw; pitch and roll stay 0. Bounds x, y in
     [-1.5, 1.5], z in [-0.5, 1.5] (the scenario's limits are ignored for this class).
     Collision geometry: primitives in place of the authors' mesh (measured by
     scripts/check-coverings.py, which checks that they cover it).
     - body: zeppelin.stl scaled 0.1, in the body frame (long axis z): x [-0.0384, 0.0571],
       y [-0.0379, 0.0418], z [-0.0954, 0.1169] (0.096 x 0.080 x 0.212). Five boxes stacked along z
       (cuts at z -0.07, -0.02, 0.07, 0.09), each the mesh's bounds in its slab + 1 mm: the Y-shaped
       tail fins, the rear hull, the mid hull with the gondola, the front hull, the nose.
       Overshoot: 1 mm over the mesh's bounds; a box surface lies at most 3.9 cm from the mesh (the
       corner of the tail box between two fins; 95 % of it within 2.8 cm).
 -->
<robot name="airship">
  <link name="world"/>
  <link name="empty_link_x"/>
  <link name="empty_link_y"/>
  <link name="empty_link_z"/>
  <link name="empty_link_yaw"/>
  <link name="empty_link_pitch"/>
  <link name="body">
    <collision><origin xyz="0.0052 0.0003 -0.0807" rpy="0 0 0"/><geometry><box size="0.0508 0.0781 0.0313"/></geometry></collision>
    <collision><origin xyz="0.0074 0.0014 -0.045" rpy="0 0 0"/><geometry><box size="0.0767 0.0759 0.06"/></geometry></collision>
    <collision><origin xyz="0.0094 0.0019 0.025" rpy="0 0 0"/><geometry><box size="0.0975 0.0816 0.1"/></geometry></collision>
    <collision><origin xyz="0.0213 0.0025 0.08" rpy="0 0 0"/><geometry><box size="0.0725 0.0716 0.03"/></geometry></collision>
    <collision><origin xyz="0.0248 0.0031 0.1015" rpy="0 0 0"/><geometry><box size="0.06 0.0595 0.0329"/></geometry></collision>
  </link>
  <joint name="joint_translation_x" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <parent link="world"/><child link="empty_link_x"/>
    <limit effort="1" lower="-1.5" upper="1.5" velocity="1"/>
  </joint>
  <joint name="joint_translation_y" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <parent link="empty_link_x"/><child link="empty_link_y"/>
    <limit effort="1" lower="-1.5" upper="1.5" velocity="1"/>
  </joint>
  <joint name="joint_translation_z" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="empty_link_y"/><child link="empty_link_z"/>
    <limit effort="1" lower="-0.5" upper="1.5" velocity="1"/>
  </joint>
  <joint name="joint_translation_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="empty_link_z"/><child link="empty_link_yaw"/>
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="1"/>
  </joint>
  <joint name="joint_translation_pitch" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <parent link="empty_link_yaw"/><child link="empty_link_pitch"/>
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="1"/>
  </joint>
  <joint name="joint_translation_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 -1.75 0"/><axis xyz="1 0 0"/>
    <parent link="empty_link_pitch"/><child link="body"/>
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="1"/>
  </joint>
</robot>
