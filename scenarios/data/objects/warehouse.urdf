<?xml version="1.0"?>
<!-- fibtree's warehouse for the Warehouse scenario, placed at (0, 0, -0.27) by the scenario: the
     authors' warehouse.obj (scale 0.5, no rotation; 15,749 triangles in 1,563 pieces) as 16
     axis-aligned boxes, in the link frame (world z = link z - 0.27). Measured and checked by
     scripts/check-coverings.py. Mesh bounds x [-4.331, 4.331], y [-7.805, 7.812], z [0, 1.647].
     Each box is the bounding box + 1 mm of every mesh piece whose centre lies in its area:
     - the floor plate (8.66 x 15.62, 1.1 cm thick; its top at world z -0.258);
     - shelf blocks, full height (link z [0.010, 1.648]): each joins the shelf units of a row that
       touch (plates at four levels, posts, end frames, cartons) and is filled solid. West row
       x [-3.83, -3.19]: y [-7.61, -3.85], [-3.53, 0.83], [1.49, 5.85]; east row x [3.19, 3.86]:
       y [-3.53, 0.83], [1.49, 5.85]; north row y [6.88, 7.51]: x [-4.09, -0.21], [0.21, 4.09];
       centre shelves y [0.82, 5.18]: x [-1.80, -1.21] and [1.17, 1.80]. The gaps between the
       blocks (0.32 m in the west row at y -3.7, the 0.42 m gap in the north row at x 0, the
       cross-aisles) are kept;
     - six pallets with cartons on the floor at x +-1.6, y -3.5, -1.9 and -0.4 (0.85-0.90 square,
       0.35-0.46 high).
     Overshoot over the mesh's bounds 1 mm. Filling the shelf units closes the 6 cm gap under
     their bottom plates (a fork could slide in there in the original) and the open shelves: a box
     surface lies up to 37 cm from the mesh (95 % within 18 cm). Every start and goal footprint of
     the scenario stays free (at least 9 mm of clearance).
 -->
<robot name="warehouse">
  <link name="root">
    <!-- floor plate -->
    <collision><origin xyz="0 0.0035 0.0056" rpy="0 0 0"/><geometry><box size="8.664 15.6195 0.0131"/></geometry></collision>
    <!-- west shelf row, south block -->
    <collision><origin xyz="-3.5264 -5.7301 0.8292" rpy="0 0 0"/><geometry><box size="0.6024 3.7582 1.6382"/></geometry></collision>
    <!-- west shelf row, middle block -->
    <collision><origin xyz="-3.518 -1.3516 0.8292" rpy="0 0 0"/><geometry><box size="0.5895 4.3624 1.6382"/></geometry></collision>
    <!-- west shelf row, north block -->
    <collision><origin xyz="-3.5104 3.6732 0.8292" rpy="0 0 0"/><geometry><box size="0.6357 4.3624 1.6382"/></geometry></collision>
    <!-- east shelf row, middle block -->
    <collision><origin xyz="3.5214 -1.3516 0.8292" rpy="0 0 0"/><geometry><box size="0.6675 4.3624 1.6382"/></geometry></collision>
    <!-- east shelf row, north block -->
    <collision><origin xyz="3.5165 3.6732 0.8292" rpy="0 0 0"/><geometry><box size="0.5924 4.3624 1.6382"/></geometry></collision>
    <!-- north shelf row, west half -->
    <collision><origin xyz="-2.1474 7.2041 0.8292" rpy="0 0 0"/><geometry><box size="3.8756 0.6009 1.6382"/></geometry></collision>
    <!-- north shelf row, east half -->
    <collision><origin xyz="2.1474 7.1939 0.8292" rpy="0 0 0"/><geometry><box size="3.8756 0.6212 1.6382"/></geometry></collision>
    <!-- centre shelves, west -->
    <collision><origin xyz="-1.5039 2.9965 0.8292" rpy="0 0 0"/><geometry><box size="0.5923 4.3624 1.6382"/></geometry></collision>
    <!-- centre shelves, east -->
    <collision><origin xyz="1.4865 2.9965 0.8292" rpy="0 0 0"/><geometry><box size="0.6321 4.3624 1.6382"/></geometry></collision>
    <!-- pallet west, y -3.5 -->
    <collision><origin xyz="-1.5651 -3.4756 0.2314" rpy="0 0 0"/><geometry><box size="0.8811 0.8483 0.4344"/></geometry></collision>
    <!-- pallet east, y -3.5 -->
    <collision><origin xyz="1.5501 -3.4656 0.2343" rpy="0 0 0"/><geometry><box size="0.9006 0.8683 0.4401"/></geometry></collision>
    <!-- pallet west, y -1.9 -->
    <collision><origin xyz="-1.5624 -1.9203 0.2435" rpy="0 0 0"/><geometry><box size="0.8483 0.8909 0.4584"/></geometry></collision>
    <!-- pallet east, y -1.9 -->
    <collision><origin xyz="1.5566 -1.9278 0.2104" rpy="0 0 0"/><geometry><box size="0.8601 0.8759 0.3924"/></geometry></collision>
    <!-- pallet west, y -0.4 -->
    <collision><origin xyz="-1.5629 -0.3758 0.2155" rpy="0 0 0"/><geometry><box size="0.8491 0.8759 0.4026"/></geometry></collision>
    <!-- pallet east, y -0.4 -->
    <collision><origin xyz="1.5726 -0.3758 0.1906" rpy="0 0 0"/><geometry><box size="0.8687 0.8759 0.3528"/></geometry></collision>
  </link>
</robot>
