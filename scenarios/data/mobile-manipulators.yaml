# Mobile Manipulators (paper: 30 DoF; the authors' 03_taskspace/03_MobileManipulators.yaml). Three
# mobile KUKA arms (MobileKukaRobotTaskSpace: base x, y in [-1.5, 1.5], yaw, 7 joints) carry their
# tool points (TCPs) at height 0.5 around a box at the origin (0.3 x 0.3 x 0.5, which the bases hit
# and the TCPs pass over): Robot1's TCP on the line y = 0 from x = -1.3 to 1.3, Robot2's on x = 0
# from y = -1.3 to 1.3, Robot3's across the plane from (1.3, 1.3) to (-1.3, -1.3); each TCP box is
# 4 cm thick (+-0.02 about its line or plane). Goal: the three TCP distances sum to at most 0.5
# (the original's per-robot thresholds of 0.1 are ignored by its loader, and so here). Tree: a
# parallel fibration over the three arms, each a partial fibration onto its TCP sphere; 7 nodes.
# The arms' geometry is fibtree's primitive cover of the KUKA meshes.
name: MobileManipulators

obstacles:
  Floor: {name: Floor, type: floor, height: -0.255, width: 10.0}
  Box: {name: Box, type: box, position: [0.0, 0.0, 0.0], size: [0.3, 0.3, 0.5]}

robots:
  Robot0: {name: MultiRobot, robots: [Robot1, Robot2, Robot3], root: True, task_space: True}
  Robot1: {name: MobileKukaRobotTaskSpace, tcp_lower_limits: [-1.5, -0.02, 0.48], tcp_upper_limits: [1.5, 0.02, 0.52]}
  Robot2: {name: MobileKukaRobotTaskSpace, tcp_lower_limits: [-0.02, -1.5, 0.48], tcp_upper_limits: [0.02, 1.5, 0.52]}
  Robot3: {name: MobileKukaRobotTaskSpace, tcp_lower_limits: [-1.5, -1.5, 0.48], tcp_upper_limits: [1.5, 1.5, 0.52]}
  Robot4: {name: SphereRobot, lower_limits: [-1.5, -0.02, 0.48], upper_limits: [1.5, 0.02, 0.52], smooth_path: True}
  Robot5: {name: SphereRobot, lower_limits: [-0.02, -1.5, 0.48], upper_limits: [0.02, 1.5, 0.52], smooth_path: True}
  Robot6: {name: SphereRobot, lower_limits: [-1.5, -1.5, 0.48], upper_limits: [1.5, 1.5, 0.52], smooth_path: True}

projections:
  Projection0: {name: ProjectionMultiRobot, parent: Robot0, children: [Robot1, Robot2, Robot3]}
  Projection1: {name: ProjectionTaskSpace, connection: [Robot1, Robot4]}
  Projection2: {name: ProjectionTaskSpace, connection: [Robot2, Robot5]}
  Projection3: {name: ProjectionTaskSpace, connection: [Robot3, Robot6]}

problem:
  start:
    type: task
    Robot4: {config: [-1.3, 0.0, 0.5]}
    Robot5: {config: [0.0, -1.3, 0.5]}
    Robot6: {config: [1.3, 1.3, 0.5]}
  goal:
    type: task
    threshold: 0.5
    Robot4: {config: [1.3, 0.0, 0.5]}
    Robot5: {config: [0.0, 1.3, 0.5]}
    Robot6: {config: [-1.3, -1.3, 0.5]}
