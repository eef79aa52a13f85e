<?xml version="1.0"?>
<!-- fibtree's lift truck (LiftTruckRobot): x, y prismatic and a continuous yaw joint whose origin
     lifts the chassis 0.05, as in the original. The loader replaces the first joint's origin (its
     rpy 0 0 3.14 included) by a pure z offset of -0.15, so the chassis frame is at z = -0.10.
     Collision geometry: primitives in place of the authors' mesh (measured by
     scripts/check-coverings.py, which checks that they cover it).
     - chassi: lifttruck.obj scaled 0.5, origin rpy (1.57, 0, 1.57), xyz (0, 0, -0.09); in the
       chassis frame x [-0.2421, 0.2418], y [-0.4872, 0.4870], z [-0.0901, 0.8164]
       (0.48 x 0.97 x 0.91; world z [-0.19, 0.72]). Eight boxes, each the mesh's bounds in its
       region + 1 mm: four wheels (z < -0.07), the chassis with the fork prongs (z < 0.2), the
       mast (y < -0.31), the load cage, the handle bar on top (z > 0.75). Overshoot: 1 mm over
       the mesh's bounds; the boxes fill the open cage and the notches of the chassis, so a box
       surface lies up to 16.5 cm from the mesh (95 % within 10.7 cm).
 -->
<robot name="lifttruck">
  <link name="world"/>
  <link name="empty_link_x"/>
  <link name="empty_link_y"/>
  <link name="chassi">
    <collision><origin xyz="-0.205 -0.4112 -0.078" rpy="0 0 0"/><geometry><box size="0.0566 0.1107 0.026"/></geometry></collision>
    <collision><origin xyz="-0.2044 0.4123 -0.0781" rpy="0 0 0"/><geometry><box size="0.0566 0.109 0.026"/></geometry></collision>
    <collision><origin xyz="0.1973 -0.4122 -0.0779" rpy="0 0 0"/><geometry><box size="0.0565 0.1078 0.0257"/></geometry></collision>
    <collision><origin xyz="0.198 0.4119 -0.078" rpy="0 0 0"/><geometry><box size="0.0567 0.1089 0.026"/></geometry></collision>
    <collision><origin xyz="-0.0001 -0.0001 0.065" rpy="0 0 0"/><geometry><box size="0.4859 0.9762 0.28"/></geometry></collision>
    <collision><origin xyz="-0.0034 -0.388 0.7813" rpy="0 0 0"/><geometry><box size="0.1517 0.1528 0.0722"/></geometry></collision>
    <collision><origin xyz="-0.001 -0.3694 0.4714" rpy="0 0 0"/><geometry><box size="0.3932 0.1288 0.5528"/></geometry></collision>
    <collision><origin xyz="-0.0008 -0.0813 0.4707" rpy="0 0 0"/><geometry><box size="0.3967 0.4674 0.5514"/></geometry></collision>
  </link>
  <joint name="joint_translation_x" type="prismatic">
    <origin xyz="-0.0 -0.0 0.0" rpy="0 0 3.14"/><axis xyz="1 0 0"/>
    <parent link="world"/><child link="empty_link_x"/>
    <limit effort="1" lower="-5.0" upper="5.0" velocity="1"/>
  </joint>
  <joint name="joint_translation_y" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <parent link="empty_link_x"/><child link="empty_link_y"/>
    <limit effort="1" lower="-5.0" upper="5.0" velocity="1"/>
  </joint>
  <joint name="joint_rotation_yaw" type="continuous">
    <origin xyz="0 0 0.05" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="empty_link_y"/><child link="chassi"/>
  </joint>
</robot>
