# Fixed on Wall (paper: 14 DoF; the authors' 03_taskspace/02_MultiRobotVerticalWall.yaml). Two
# fixed KUKA LWR arms (bases at y = -0.15 and +0.15) hold their tool points (TCPs) on a wall slab
# x [0.38, 0.43] while the TCPs swap sides: Robot1Tcp (0.4, -0.2, 1.0) -> (0.4, 0.2, 0.7) and
# Robot2Tcp (0.4, 0, 1.0) -> (0.4, -0.2, 0.6); the TCP paths cross. Goal: the two TCP distances
# sum to at most 0.05. Tree: a parallel fibration over the arms, each arm a partial fibration
# (ProjectionTaskSpace) onto its TCP sphere; 5 nodes, 14 -> 7 + 7 -> 3 + 3. The arms' geometry is
# fibtree's primitive cover of the KUKA meshes (robots/kuka_lwr/kuka_endeffector.urdf); the world
# is the original's (a floor and the wall box).
name: MultiRobotVerticalWall

robots:
  RobotAll: {name: MultiRobot, robots: [Robot1, Robot2], task_space: True, root: True}
  Robot1: {name: KukaRobotTaskSpace, translation: [0, -0.15, 0]}
  Robot2: {name: KukaRobotTaskSpace, translation: [0, 0.15, 0]}
  Robot1Tcp: {name: SphereRobot, lower_limits: [0.38, -0.5, 0], upper_limits: [0.43, 0.5, 2], smooth_path: True}
  Robot2Tcp: {name: SphereRobot, lower_limits: [0.38, -0.5, 0], upper_limits: [0.43, 0.5, 2], smooth_path: True}

obstacles:
  Floor: {name: Floor, type: floor}
  Wall: {name: Box, type: box, position: [0.5, 0.0, 0.75], size: [0.16, 2.0, 1.5]}

projections:
  Projection0: {name: ProjectionMultiRobot, parent: RobotAll, children: [Robot1, Robot2]}
  Projection1: {name: ProjectionTaskSpace, connection: [Robot1, Robot1Tcp]}
  Projection2: {name: ProjectionTaskSpace, connection: [Robot2, Robot2Tcp]}

problem:
  start:
    type: task
    max_iterations: 200
    Robot1Tcp: {config: [0.4, -0.2, 1.0]}
    Robot2Tcp: {config: [0.4, 0.0, 1.0]}
  goal:
    type: task
    threshold: 0.05
    max_iterations: 200
    Robot1Tcp: {config: [0.4, 0.2, 0.7]}
    Robot2Tcp: {config: [0.4, -0.2, 0.6]}
