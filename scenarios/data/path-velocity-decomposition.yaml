# Path Velocity Decomposition: a time-based mobile manipulator (base x, y, arm-base yaw, seven arm
# joints and time; speed limit 1 per second over its ten configuration numbers, at most 20 s)
# moves its TCP from (-1, -1, 0.7) to (1, 1, 0.7) past three pillars (the middle one blocks the
# TCP band) while three other mobile arms drive through the room on straight lines in their
# configuration space over [0, 20] s. Tree: the timed robot over the same robot without time
# (Projection_TimeBased: the fiber is time), over its TCP (ProjectionTaskSpace). Only the timed
# root sees the moving arms (at each state's time); the nodes below plan against the static world.
# The KUKA LWR meshes are approximated by cylinders and boxes
# (robots/kuka_lwr/kuka_endeffector_mobile.urdf). Goal: the TCP within 0.5 of its target at a time
# in the window (from the earliest possible arrival to max_time).
name: PathVelocityDecomposition

obstacles:
  Obstacle0: {name: Floor, type: floor, height: -0.255}
  Obstacle1: {name: Box, type: box, position: [-1.1, 0.0, 0.0], size: [0.3, 0.3, 0.8]}
  Obstacle2: {name: Box, type: box, position: [0.0, 0.0, 0.0], size: [0.3, 0.3, 1.8]}
  Obstacle3: {name: Box, type: box, position: [1.1, 0.0, 0.0], size: [0.3, 0.3, 0.8]}
  # Moving arms: configurations (x, y, yaw, q1..q7) at time_start and time_goal.
  Obstacle4:
    name: TimeBasedMobileKukaRobotTaskSpace
    type: robot
    start: [0.5, 1.0, -1.57, -0.5, 0.0, 0.57, 1, 2, 0.24, -0.21]
    time_start: 0.0
    goal: [-0.5, 1.0, 1.57, 0.5, 0.0, -0.57, 1, 2, 0.24, 0.21]
    time_goal: 20.0
  # The original file names two obstacles Obstacle5; both are built (as the original's parser does).
  Obstacle5:
    name: TimeBasedMobileKukaRobotTaskSpace
    type: robot
    start: [-0.5, 1.0, 1.57, -0.5, 0.0, 0.57, 1, 2, 0.24, -0.21]
    time_start: 0.0
    goal: [-0.5, -1.0, 0.785, 0.5, 0.0, -0.57, 1, 2, 0.24, 0.21]
    time_goal: 20.0
  Obstacle5:
    name: TimeBasedMobileKukaRobotTaskSpace
    type: robot
    start: [0.5, -0.5, 1.57, -0.5, 0.0, 0.57, 1, 2, 0.24, -0.21]
    time_start: 0.0
    goal: [0.5, -1.5, 0.785, 0.5, 0.0, -0.57, 1, 2, 0.24, 0.21]
    time_goal: 20.0

robots:
  Robot1:
    name: TimeBasedMobileKukaRobotTaskSpaceWithDynamicalConstraints
    max_velocity: 1.0
    max_time: 20.0
    tcp_lower_limits: [-1.5, -1.5, 0.68]
    tcp_upper_limits: [1.5, 1.5, 0.72]
    root: True
  Robot2:
    name: MobileKukaRobotTaskSpace
    tcp_lower_limits: [-1.5, -1.5, 0.68]
    tcp_upper_limits: [1.5, 1.5, 0.72]
  Robot3:
    name: SphereRobot
    lower_limits: [-1.5, -1.5, 0.68]
    upper_limits: [1.5, 1.5, 0.72]

projections:
  Projection0: {name: Projection_TimeBased, connection: [Robot1, Robot2]}
  Projection1: {name: ProjectionTaskSpace, connection: [Robot2, Robot3]}

problem:
  start:
    type: task
    time: 0
    Robot3: {config: [-1.0, -1.0, 0.7]}
  goal:
    type: time
    threshold: 0.5
    Robot3: {config: [1.0, 1.0, 0.7]}
