<?xml version="1.0"?>
<!-- fibtree's pipe for Drones in Pipe, placed at the origin by the scenario: the authors' pipe.obj
     (scale 0.5, rpy (1.57, 0, 1.57)) as primitives, all in the world frame, each turned about z
     only (measured and checked by scripts/check-coverings.py). Mesh bounds x [-3.584, 3.576],
     y [-3.580, 3.580], z [-0.002, 10.002]. Because 1.57 is not quite pi/2, the mesh leans 0.8 mrad
     towards -x (8 mm over its height) and is turned -0.046 degrees about z; the boxes follow.
     - Tube: a 32-gon prism, vertices at radius 2.4 (inside) and 2.5 (outside), z [0, 10], open at
       both ends. 32 boxes, one per side, each the bounds of its side's vertices in the side's
       frame + 1 mm (radial 2.380 to 2.497, 0.49 wide, z [-0.003, 10.003]). Overshoot at most 9 mm
       (the lean plus the margin).
     - Five grates at z 2.5, 3.75, 5.0, 6.25, 7.5, turned 0, 72, 54, 36, 18 degrees: each a square
       lattice (half-size 2.5625, so its corners reach r 3.62, outside the tube) of 9 + 9 crossing
       bars 0.625 m apart. An inner bar's cross-section is a square of diagonal 0.125 standing on an
       edge (a diamond): each is a box 5.127 long and 0.091-0.093 square, turned 45 degrees about
       its own axis, fitted to the bar's vertices + 1 mm (the lean takes up to 3 mm of that). The
       four border bars are flattened on the inner side: a diamond box plus an upright box over the
       inner half (0.064 x 0.125). 18 + 4 = 22 boxes per grate: 142 boxes with the tube.
     Overshoot over the mesh's bounds 3 mm; a box surface lies at most 4.9 cm from the mesh (the
     bars' square ends, at r > 2.5 outside the tube), 95 % within 3.6 cm (the inner half boxes of
     the border bars, also outside the tube); along the inner bars within 1-4 mm.
 -->
<robot name="pipe">
  <link name="root">
    <collision><origin xyz="2.4227 0.2371 5.0019" rpy="0 0 0.097378"/><geometry><box size="0.1094 0.4929 10.0021"/></geometry></collision>
    <collision><origin xyz="2.3301 0.7048 5.0019" rpy="0 0 0.293728"/><geometry><box size="0.1091 0.4921 10.0022"/></geometry></collision>
    <collision><origin xyz="2.1481 1.146 5.0017" rpy="0 0 0.490078"/><geometry><box size="0.1085 0.4921 10.0022"/></geometry></collision>
    <collision><origin xyz="1.8836 1.5433 5.0015" rpy="0 0 0.686427"/><geometry><box size="0.1077 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="1.5467 1.8816 5.0012" rpy="0 0 0.882777"/><geometry><box size="0.1066 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="1.1502 2.1477 5.0009" rpy="0 0 1.079126"/><geometry><box size="0.1053 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="0.7093 2.3315 5.0006" rpy="0 0 1.275476"/><geometry><box size="0.1038 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="0.2409 2.4259 5.0002" rpy="0 0 1.471825"/><geometry><box size="0.1023 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="-0.2371 2.427 4.9998" rpy="0 0 1.668175"/><geometry><box size="0.1023 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="-0.7062 2.3349 4.9994" rpy="0 0 1.864524"/><geometry><box size="0.1038 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="-1.1485 2.1529 4.9991" rpy="0 0 2.060874"/><geometry><box size="0.1053 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="-1.5469 1.8879 4.9988" rpy="0 0 2.257223"/><geometry><box size="0.1066 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="-1.8859 1.5502 4.9985" rpy="0 0 2.453573"/><geometry><box size="0.1077 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="-2.1525 1.1527 4.9983" rpy="0 0 2.649922"/><geometry><box size="0.1085 0.4921 10.0022"/></geometry></collision>
    <collision><origin xyz="-2.3366 0.7096 4.9981" rpy="0 0 2.846272"/><geometry><box size="0.1091 0.4944 10.0022"/></geometry></collision>
    <collision><origin xyz="-2.4303 0.2409 4.9981" rpy="0 0 3.042622"/><geometry><box size="0.1094 0.4929 10.0021"/></geometry></collision>
    <collision><origin xyz="-2.4306 -0.2371 4.9981" rpy="0 0 3.238971"/><geometry><box size="0.1094 0.4929 10.0021"/></geometry></collision>
    <collision><origin xyz="-2.3378 -0.7059 4.9981" rpy="0 0 3.435321"/><geometry><box size="0.1091 0.4944 10.0022"/></geometry></collision>
    <collision><origin xyz="-2.1543 -1.1493 4.9983" rpy="0 0 3.631670"/><geometry><box size="0.1085 0.4921 10.0022"/></geometry></collision>
    <collision><origin xyz="-1.8884 -1.5472 4.9985" rpy="0 0 3.828020"/><geometry><box size="0.1077 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="-1.5499 -1.8855 4.9988" rpy="0 0 4.024369"/><geometry><box size="0.1066 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="-1.152 -2.151 4.9991" rpy="0 0 4.220719"/><geometry><box size="0.1053 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="-0.71 -2.3338 4.9994" rpy="0 0 4.417068"/><geometry><box size="0.1038 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="-0.241 -2.4267 4.9998" rpy="0 0 4.613418"/><geometry><box size="0.1023 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="0.237 -2.4263 5.0002" rpy="0 0 4.809767"/><geometry><box size="0.1023 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="0.7056 -2.3327 5.0006" rpy="0 0 5.006117"/><geometry><box size="0.1038 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="1.1468 -2.1496 5.0009" rpy="0 0 5.202467"/><geometry><box size="0.1053 0.4921 10.0024"/></geometry></collision>
    <collision><origin xyz="1.5437 -1.884 5.0012" rpy="0 0 5.398816"/><geometry><box size="0.1066 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="1.8811 -1.5463 5.0015" rpy="0 0 5.595166"/><geometry><box size="0.1077 0.4921 10.0023"/></geometry></collision>
    <collision><origin xyz="2.1463 -1.1494 5.0017" rpy="0 0 5.791515"/><geometry><box size="0.1085 0.4921 10.0022"/></geometry></collision>
    <collision><origin xyz="2.329 -0.7085 5.0019" rpy="0 0 5.987865"/><geometry><box size="0.1091 0.4921 10.0022"/></geometry></collision>
    <collision><origin xyz="2.4223 -0.2409 5.0019" rpy="0 0 6.184214"/><geometry><box size="0.1094 0.4929 10.0021"/></geometry></collision>
    <!-- grate at z 2.50, turned 0 deg -->
    <collision><origin xyz="-0.004 -2.4687 2.5" rpy="0 0 -0.000796"/><geometry><box size="5.0021 0.0645 0.131"/></geometry></collision>
    <collision><origin xyz="-0.004 -2.5 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-0.0035 -1.875 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-0.003 -1.25 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-0.0025 -0.625 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-0.002 0 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-0.0015 0.625 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-0.001 1.25 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-0.0005 1.875 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="0 2.4688 2.5" rpy="0 0 -0.000796"/><geometry><box size="4.9549 0.0645 0.1262"/></geometry></collision>
    <collision><origin xyz="0 2.5 2.5" rpy="0.785398 0.000000 -0.000796"/><geometry><box size="5.127 0.0932 0.0932"/></geometry></collision>
    <collision><origin xyz="-2.4707 0.002 2.4971" rpy="0 0 -0.000796"/><geometry><box size="0.0645 5.002 0.1251"/></geometry></collision>
    <collision><origin xyz="-2.502 0.002 2.498" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="-1.877 0.0015 2.4985" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="-1.252 0.001 2.499" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="-0.627 0.0005 2.4995" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="-0.002 0 2.5" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="0.623 -0.0005 2.5005" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="1.248 -0.001 2.501" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="1.873 -0.0015 2.5015" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <collision><origin xyz="2.4668 -0.002 2.5029" rpy="0 0 -0.000796"/><geometry><box size="0.0645 5.002 0.1251"/></geometry></collision>
    <collision><origin xyz="2.498 -0.002 2.502" rpy="0.000000 -0.785398 -0.000796"/><geometry><box size="0.0905 5.127 0.0905"/></geometry></collision>
    <!-- grate at z 3.75, turned 72 deg -->
    <collision><origin xyz="2.3443 -0.7648 3.7529" rpy="0 0 1.255841"/><geometry><box size="5.002 0.0645 0.1262"/></geometry></collision>
    <collision><origin xyz="2.374 -0.7744 3.7519" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="1.7798 -0.5808 3.7514" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="1.1855 -0.3872 3.7509" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="0.5913 -0.1936 3.7505" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="-0.003 0 3.75" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="-0.5972 0.1936 3.7495" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="-1.1915 0.3872 3.7491" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="-1.7858 0.5808 3.7486" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="-2.3503 0.7648 3.7471" rpy="0 0 1.255841"/><geometry><box size="5.002 0.0645 0.1262"/></geometry></collision>
    <collision><origin xyz="-2.38 0.7744 3.7481" rpy="0.785398 0.000000 1.255841"/><geometry><box size="5.127 0.0913 0.0913"/></geometry></collision>
    <collision><origin xyz="-0.7677 -2.3473 3.7482" rpy="0 0 1.255841"/><geometry><box size="0.0645 5.002 0.1284"/></geometry></collision>
    <collision><origin xyz="-0.7774 -2.377 3.7494" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.0931 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="-0.5838 -1.7828 3.7495" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.093 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="-0.3902 -1.1885 3.7497" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.093 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="-0.1966 -0.5943 3.7498" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.093 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="-0.003 0 3.75" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.093 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="0.1906 0.5943 3.7502" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.093 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="0.3842 1.1885 3.7503" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.093 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="0.5778 1.7828 3.7505" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.093 5.127 0.0931"/></geometry></collision>
    <collision><origin xyz="0.7617 2.3473 3.7518" rpy="0 0 1.255841"/><geometry><box size="0.0645 5.002 0.1284"/></geometry></collision>
    <collision><origin xyz="0.7715 2.3771 3.7506" rpy="0.000000 -0.785398 1.255841"/><geometry><box size="0.0931 5.127 0.0931"/></geometry></collision>
    <!-- grate at z 5.00, turned 54 deg -->
    <collision><origin xyz="1.9921 -1.4527 5.0027" rpy="0 0 0.941681"/><geometry><box size="5.002 0.0645 0.1272"/></geometry></collision>
    <collision><origin xyz="2.0174 -1.4711 5.0016" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="1.512 -1.1033 5.0012" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="1.0067 -0.7355 5.0008" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="0.5014 -0.3678 5.0004" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="-0.004 0 5" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="-0.5093 0.3678 4.9996" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="-1.0147 0.7355 4.9992" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="-1.52 1.1033 4.9988" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="-2.0001 1.4527 4.9973" rpy="0 0 0.941681"/><geometry><box size="5.002 0.0645 0.1272"/></geometry></collision>
    <collision><origin xyz="-2.0254 1.4711 4.9984" rpy="0.785398 0.000000 0.941681"/><geometry><box size="5.127 0.0921 0.0921"/></geometry></collision>
    <collision><origin xyz="-1.4566 -1.9961 4.9977" rpy="0 0 0.941681"/><geometry><box size="0.0645 5.002 0.1279"/></geometry></collision>
    <collision><origin xyz="-1.4751 -2.0214 4.9988" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="-1.1073 -1.516 4.9991" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="-0.7395 -1.0107 4.9994" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="-0.3717 -0.5053 4.9997" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="-0.004 0 5" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0926 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="0.3638 0.5053 5.0003" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="0.7316 1.0107 5.0006" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="1.0993 1.516 5.0009" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <collision><origin xyz="1.4487 1.9961 5.0023" rpy="0 0 0.941681"/><geometry><box size="0.0645 5.002 0.1279"/></geometry></collision>
    <collision><origin xyz="1.4671 2.0214 5.0012" rpy="0.000000 -0.785398 0.941681"/><geometry><box size="0.0927 5.127 0.0927"/></geometry></collision>
    <!-- grate at z 6.25, turned 36 deg -->
    <collision><origin xyz="1.4445 -1.9984 6.2523" rpy="0 0 0.627522"/><geometry><box size="5.002 0.0645 0.1279"/></geometry></collision>
    <collision><origin xyz="1.4629 -2.0237 6.2512" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0927"/></geometry></collision>
    <collision><origin xyz="1.0959 -1.5178 6.2509" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0926"/></geometry></collision>
    <collision><origin xyz="0.7289 -1.0119 6.2506" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0926"/></geometry></collision>
    <collision><origin xyz="0.362 -0.5059 6.2503" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0926"/></geometry></collision>
    <collision><origin xyz="-0.005 0 6.25" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0926"/></geometry></collision>
    <collision><origin xyz="-0.3719 0.5059 6.2497" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0926"/></geometry></collision>
    <collision><origin xyz="-0.7389 1.0119 6.2494" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0926"/></geometry></collision>
    <collision><origin xyz="-1.1059 1.5178 6.2491" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0926"/></geometry></collision>
    <collision><origin xyz="-1.4544 1.9984 6.2477" rpy="0 0 0.627522"/><geometry><box size="5.002 0.0645 0.1279"/></geometry></collision>
    <collision><origin xyz="-1.4728 2.0237 6.2488" rpy="0.785398 0.000000 0.627522"/><geometry><box size="5.127 0.0927 0.0927"/></geometry></collision>
    <collision><origin xyz="-2.0034 -1.4495 6.2473" rpy="0 0 0.627522"/><geometry><box size="0.0645 5.002 0.1272"/></geometry></collision>
    <collision><origin xyz="-2.0287 -1.4679 6.2484" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="-1.5228 -1.1009 6.2488" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="-1.0168 -0.7339 6.2492" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="-0.5109 -0.367 6.2496" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="-0.005 0 6.25" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="0.501 0.367 6.2504" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="1.0069 0.7339 6.2508" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="1.5128 1.1009 6.2512" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <collision><origin xyz="1.9934 1.4495 6.2527" rpy="0 0 0.627522"/><geometry><box size="0.0645 5.002 0.1272"/></geometry></collision>
    <collision><origin xyz="2.0187 1.4679 6.2516" rpy="0.000000 -0.785398 0.627522"/><geometry><box size="0.0921 5.127 0.0921"/></geometry></collision>
    <!-- grate at z 7.50, turned 18 deg -->
    <collision><origin xyz="0.755 -2.3485 7.5018" rpy="0 0 0.313363"/><geometry><box size="5.002 0.0645 0.1284"/></geometry></collision>
    <collision><origin xyz="0.7647 -2.3783 7.5006" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.0931"/></geometry></collision>
    <collision><origin xyz="0.572 -1.7837 7.5005" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.093"/></geometry></collision>
    <collision><origin xyz="0.3794 -1.1891 7.5003" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.093"/></geometry></collision>
    <collision><origin xyz="0.1867 -0.5946 7.5002" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.093"/></geometry></collision>
    <collision><origin xyz="-0.006 0 7.5" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.093"/></geometry></collision>
    <collision><origin xyz="-0.1986 0.5946 7.4998" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.093"/></geometry></collision>
    <collision><origin xyz="-0.3913 1.1891 7.4997" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.093"/></geometry></collision>
    <collision><origin xyz="-0.584 1.7837 7.4995" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.093"/></geometry></collision>
    <collision><origin xyz="-0.7669 2.3485 7.4982" rpy="0 0 0.313363"/><geometry><box size="5.002 0.0645 0.1284"/></geometry></collision>
    <collision><origin xyz="-0.7766 2.3783 7.4994" rpy="0.785398 0.000000 0.313363"/><geometry><box size="5.127 0.0931 0.0931"/></geometry></collision>
    <collision><origin xyz="-2.3545 -0.761 7.4971" rpy="0 0 0.313363"/><geometry><box size="0.0645 5.002 0.1262"/></geometry></collision>
    <collision><origin xyz="-2.3842 -0.7706 7.4981" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="-1.7897 -0.578 7.4986" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="-1.1951 -0.3853 7.4991" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="-0.6005 -0.1927 7.4995" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="-0.006 0 7.5" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="0.5886 0.1927 7.5005" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="1.1832 0.3853 7.5009" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="1.7777 0.578 7.5014" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
    <collision><origin xyz="2.3426 0.761 7.5029" rpy="0 0 0.313363"/><geometry><box size="0.0645 5.002 0.1262"/></geometry></collision>
    <collision><origin xyz="2.3723 0.7707 7.5019" rpy="0.000000 -0.785398 0.313363"/><geometry><box size="0.0913 5.127 0.0913"/></geometry></collision>
  </link>
</robot>
