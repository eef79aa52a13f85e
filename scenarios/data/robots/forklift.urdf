<?xml version="1.0"?>
<!-- fibtree's forklift (MobileCarForklift): x, y prismatic and a continuous yaw joint whose origin
     lifts the chassis 0.05, as in the original. The loader replaces the first joint's origin (its
     rpy 0 0 3.14 included) by a pure z offset of -0.2, so the chassis frame is at z = -0.15.
     Collision geometry: primitives in place of the authors' mesh (measured by
     scripts/check-coverings.py, which checks that they cover it).
     - chassi: forklift.obj scaled 0.25, origin rpy (1.57, 0, 1.57), xyz (0, 0, -0.09); in the
       chassis frame x [-0.7752, 0.7753], y [-0.2536, 0.2534], z [-0.0895, 1.1020]
       (1.55 x 0.51 x 1.19; world z [-0.24, 0.95]). 15 boxes, each the mesh's bounds in its region
       + 1 mm: lower body with wheels and counterweight (z < 0.22, x < 0.16), the two forks
       (x > 0.16; 0.62 x 0.06 x 0.02 each), fork carriage, mast, mast head, upper body
       (0.22 < z < 0.42), overhead guard roof, its two rear posts, seat back, two levers, steering
       wheel, front guard. Overshoot: 1 mm over the mesh's bounds; the boxes fill the cab space
       between the guard posts and the hollows of the body, so a box surface lies up to 11.6 cm
       from the mesh (95 % within 8.1 cm).
 -->
<robot name="forklift">
  <link name="world"/>
  <link name="empty_link_x"/>
  <link name="empty_link_y"/>
  <link name="chassi">
    <collision><origin xyz="-0.3052 -0.0001 0.0672" rpy="0 0 0"/><geometry><box size="0.9402 0.5089 0.3155"/></geometry></collision>
    <collision><origin xyz="0.4656 -0.1297 -0.0424" rpy="0 0 0"/><geometry><box size="0.6209 0.0621 0.0223"/></geometry></collision>
    <collision><origin xyz="0.4657 0.129 -0.0424" rpy="0 0 0"/><geometry><box size="0.6212 0.0621 0.0223"/></geometry></collision>
    <collision><origin xyz="0.119 -0.0001 0.4045" rpy="0 0 0"/><geometry><box size="0.0424 0.5089 0.379"/></geometry></collision>
    <collision><origin xyz="-0.0349 0.0001 0.939" rpy="0 0 0"/><geometry><box size="0.1901 0.432 0.3279"/></geometry></collision>
    <collision><origin xyz="-0.0022 0 0.5" rpy="0 0 0"/><geometry><box size="0.1256 0.462 0.5699"/></geometry></collision>
    <collision><origin xyz="-0.4156 0.0005 0.32" rpy="0 0 0"/><geometry><box size="0.7212 0.4771 0.21"/></geometry></collision>
    <collision><origin xyz="-0.3995 0.0003 0.8282" rpy="0 0 0"/><geometry><box size="0.5589 0.4324 0.1059"/></geometry></collision>
    <collision><origin xyz="-0.6638 -0.2007 0.5997" rpy="0 0 0"/><geometry><box size="0.0402 0.0295 0.3692"/></geometry></collision>
    <collision><origin xyz="-0.6635 0.2018 0.6022" rpy="0 0 0"/><geometry><box size="0.0402 0.0295 0.3655"/></geometry></collision>
    <collision><origin xyz="-0.5638 -0.0059 0.4998" rpy="0 0 0"/><geometry><box size="0.0907 0.1967 0.1695"/></geometry></collision>
    <collision><origin xyz="-0.4395 -0.1673 0.4514" rpy="0 0 0"/><geometry><box size="0.0483 0.052 0.071"/></geometry></collision>
    <collision><origin xyz="-0.4392 0.168 0.451" rpy="0 0 0"/><geometry><box size="0.0483 0.052 0.0717"/></geometry></collision>
    <collision><origin xyz="-0.2523 0.0013 0.5343" rpy="0 0 0"/><geometry><box size="0.1543 0.1707 0.1806"/></geometry></collision>
    <collision><origin xyz="-0.1302 0.0001 0.6" rpy="0 0 0"/><geometry><box size="0.1096 0.4621 0.37"/></geometry></collision>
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
