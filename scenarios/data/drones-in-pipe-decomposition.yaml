# Drones in Pipe, decomposition tree: a parallel fibration of the 96-DoF swarm onto the sixteen drones
# (6 DoF each), and each drone onto a sphere at its position (R3; roll, pitch, yaw dropped by
# Projection_R3R2SO2_R3). 33 factors. The spheres have radius 0.15 as in the original's
# decomposition file (its prioritization file uses 0.1). Problem as in drones-in-pipe.yaml.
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
  Sphere1: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere2: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere3: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere4: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere5: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere6: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere7: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere8: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere9: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere10: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere11: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere12: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere13: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere14: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere15: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere16: {name: SphereRobot, radius: 0.15, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}

projections:
  Split: {name: ProjectionMultiRobot, parent: Swarm, children: [Drone1, Drone2, Drone3, Drone4, Drone5, Drone6, Drone7, Drone8, Drone9, Drone10, Drone11, Drone12, Drone13, Drone14, Drone15, Drone16]}
  Point1: {name: Projection_R3R2SO2_R3, connection: [Drone1, Sphere1]}
  Point2: {name: Projection_R3R2SO2_R3, connection: [Drone2, Sphere2]}
  Point3: {name: Projection_R3R2SO2_R3, connection: [Drone3, Sphere3]}
  Point4: {name: Projection_R3R2SO2_R3, connection: [Drone4, Sphere4]}
  Point5: {name: Projection_R3R2SO2_R3, connection: [Drone5, Sphere5]}
  Point6: {name: Projection_R3R2SO2_R3, connection: [Drone6, Sphere6]}
  Point7: {name: Projection_R3R2SO2_R3, connection: [Drone7, Sphere7]}
  Point8: {name: Projection_R3R2SO2_R3, connection: [Drone8, Sphere8]}
  Point9: {name: Projection_R3R2SO2_R3, connection: [Drone9, Sphere9]}
  Point10: {name: Projection_R3R2SO2_R3, connection: [Drone10, Sphere10]}
  Point11: {name: Projection_R3R2SO2_R3, connection: [Drone11, Sphere11]}
  Point12: {name: Projection_R3R2SO2_R3, connection: [Drone12, Sphere12]}
  Point13: {name: Projection_R3R2SO2_R3, connection: [Drone13, Sphere13]}
  Point14: {name: Projection_R3R2SO2_R3, connection: [Drone14, Sphere14]}
  Point15: {name: Projection_R3R2SO2_R3, connection: [Drone15, Sphere15]}
  Point16: {name: Projection_R3R2SO2_R3, connection: [Drone16, Sphere16]}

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
