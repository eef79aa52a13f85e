<?xml version="1.0"?>
<!-- fibtree's mobile KUKA base alone (MobileKukaBase), the child of MobileKukaRobot in the
     decomposition and prioritization trees: x, y prismatic (+-1.5 unless the scenario sets limits)
     carrying base_link_robot, a cylinder of radius 0.25 and length 0.1 centred on the base frame
     (the loader puts the base frame at z = -0.2, so z in [-0.25, -0.15]); then a continuous yaw
     joint the planner never moves (2 coordinates). Primitives only, as in the original: no
     approximation. -->
<robot name="kuka_lwr">
  <link name="world"/>
  <link name="empty_link_x"/>
  <link name="empty_link_y"/>
  <link name="base_link_robot">
    <collision><origin rpy="0 0 0" xyz="0 0 0"/><geometry><cylinder radius="0.25" length="0.1"/></geometry></collision>
  </link>
  <joint name="joint_translation_x" type="prismatic">
    <origin xyz="-0.0 -0.0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <parent link="world"/><child link="empty_link_x"/>
    <limit effort="1" lower="-1.5" upper="1.5" velocity="1"/>
  </joint>
  <joint name="joint_translation_y" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <parent link="empty_link_x"/><child link="empty_link_y"/>
    <limit effort="1" lower="-1.5" upper="1.5" velocity="1"/>
  </joint>
  <joint name="joint_rotation_yaw" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <parent link="empty_link_y"/><child link="base_link_robot"/>
  </joint>
</robot>
