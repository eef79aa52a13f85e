# Drones in Pipe: sixteen drones (Drone: x, y, z, roll, pitch, yaw; roll and pitch in [-0.57, 0.57])
# fly up a vertical pipe (radius 2.4-2.5, 10 m tall) through five grates of bars 0.625 m apart, each
# grate turned against the one below (0, 72, 54, 36, 18 degrees). They start at z = 0 on three rings
# (r 0.5: 4 drones, r 1.2: 5, r 1.9: 7) and end at the same x, y at z = 10. Bounds [-2, 2]^2 x [-1, 11].
# The pipe (objects/pipe.urdf, 142 boxes) and the drone (robots/dddk_with_joints.urdf,
# 10 boxes) approximate the original meshes. Config sextuples go to Drone1..Drone16.
# Goal: within 2.0 (sum over the drones).
# Root only; see the -decomposition and -prioritization variants.
name: DronesInPipe

obstacles:
  # A vertical tube (radius 2.4-2.5, z in [0, 10]) with five square grates, as primitives.
  Pipe: {type: urdf, filename: objects/pipe.urdf, position: [0, 0, 0]}

robots:
  Swarm: {name: MultiRobot, robots: [Drone1, Drone2, Drone3, Drone4, Drone5, Drone6, Drone7, Drone8, Drone9, Drone10, Drone11, Drone12, Drone13, Drone14, Drone15, Drone16], root: True}
  Drone1: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone2: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone3: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone4: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone5: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone6: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone7: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone8: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone9: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone10: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone11: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone12: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone13: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone14: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone15: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Drone16: {name: Drone, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}

problem:
  start:
    type: joint
    config: [0.5, 0, 0, 0, 0, 0,
             0, 0.5, 0, 0, 0, 0,
             -0.5, 0, 0, 0, 0, 0,
             0, -0.5, 0, 0, 0, 0,
             1.2, 0, 0, 0, 0, 0,
             0.371, 1.141, 0, 0, 0, 0,
             -0.971, 0.705, 0, 0, 0, 0,
             -0.971, -0.705, 0, 0, 0, 0,
             0.371, -1.141, 0, 0, 0, 0,
             1.9, 0, 0, 0, 0, 0,
             1.185, 1.485, 0, 0, 0, 0,
             -0.423, 1.852, 0, 0, 0, 0,
             -1.712, 0.824, 0, 0, 0, 0,
             -1.712, -0.824, 0, 0, 0, 0,
             -0.423, -1.852, 0, 0, 0, 0,
             1.185, -1.485, 0, 0, 0, 0]
  goal:
    type: joint
    config: [0.5, 0, 10, 0, 0, 0,
             0, 0.5, 10, 0, 0, 0,
             -0.5, 0, 10, 0, 0, 0,
             0, -0.5, 10, 0, 0, 0,
             1.2, 0, 10, 0, 0, 0,
             0.371, 1.141, 10, 0, 0, 0,
             -0.971, 0.705, 10, 0, 0, 0,
             -0.971, -0.705, 10, 0, 0, 0,
             0.371, -1.141, 10, 0, 0, 0,
             1.9, 0, 10, 0, 0, 0,
             1.185, 1.485, 10, 0, 0, 0,
             -0.423, 1.852, 10, 0, 0, 0,
             -1.712, 0.824, 10, 0, 0, 0,
             -1.712, -0.824, 10, 0, 0, 0,
             -0.423, -1.852, 10, 0, 0, 0,
             1.185, -1.485, 10, 0, 0, 0]
    threshold: 2
