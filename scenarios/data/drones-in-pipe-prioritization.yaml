# Drones in Pipe, prioritization tree: 32 factors alternating two sequential fibrations, as in the
# original: the last drone is reduced to a sphere of radius 0.1 at its position
# (Projection_XR3R2SO2_XR3), then dropped (ProjectionSubspace), down to Drone1 and its sphere
# (Projection_R3R2SO2_R3). Priority Drone1, ..., Drone16; the config order follows the nesting
# (Drone1 first). The original nests [Rest, A] so that its first config block belongs to its last
# drone Q; the drones are identical, so this is a relabelling.
name: DronesInPipe

obstacles:
  # A vertical tube (radius 2.4-2.5, z in [0, 10]) with five square grates, as primitives.
  Pipe: {type: urdf, filename: objects/pipe.urdf, position: [0, 0, 0]}

robots:
  Team16: {name: MultiRobot, robots: [Team15, Drone16], root: True}
  Team16Sphere: {name: MultiRobot, robots: [Team15, Sphere16]}
  Team15: {name: MultiRobot, robots: [Team14, Drone15]}
  Team15Sphere: {name: MultiRobot, robots: [Team14, Sphere15]}
  Team14: {name: MultiRobot, robots: [Team13, Drone14]}
  Team14Sphere: {name: MultiRobot, robots: [Team13, Sphere14]}
  Team13: {name: MultiRobot, robots: [Team12, Drone13]}
  Team13Sphere: {name: MultiRobot, robots: [Team12, Sphere13]}
  Team12: {name: MultiRobot, robots: [Team11, Drone12]}
  Team12Sphere: {name: MultiRobot, robots: [Team11, Sphere12]}
  Team11: {name: MultiRobot, robots: [Team10, Drone11]}
  Team11Sphere: {name: MultiRobot, robots: [Team10, Sphere11]}
  Team10: {name: MultiRobot, robots: [Team9, Drone10]}
  Team10Sphere: {name: MultiRobot, robots: [Team9, Sphere10]}
  Team9: {name: MultiRobot, robots: [Team8, Drone9]}
  Team9Sphere: {name: MultiRobot, robots: [Team8, Sphere9]}
  Team8: {name: MultiRobot, robots: [Team7, Drone8]}
  Team8Sphere: {name: MultiRobot, robots: [Team7, Sphere8]}
  Team7: {name: MultiRobot, robots: [Team6, Drone7]}
  Team7Sphere: {name: MultiRobot, robots: [Team6, Sphere7]}
  Team6: {name: MultiRobot, robots: [Team5, Drone6]}
  Team6Sphere: {name: MultiRobot, robots: [Team5, Sphere6]}
  Team5: {name: MultiRobot, robots: [Team4, Drone5]}
  Team5Sphere: {name: MultiRobot, robots: [Team4, Sphere5]}
  Team4: {name: MultiRobot, robots: [Team3, Drone4]}
  Team4Sphere: {name: MultiRobot, robots: [Team3, Sphere4]}
  Team3: {name: MultiRobot, robots: [Team2, Drone3]}
  Team3Sphere: {name: MultiRobot, robots: [Team2, Sphere3]}
  Team2: {name: MultiRobot, robots: [Drone1, Drone2]}
  Team2Sphere: {name: MultiRobot, robots: [Drone1, Sphere2]}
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
  Sphere1: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere2: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere3: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere4: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere5: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere6: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere7: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere8: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere9: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere10: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere11: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere12: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere13: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere14: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere15: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}
  Sphere16: {name: SphereRobot, radius: 0.1, lower_limits: [-2, -2, -1], upper_limits: [2, 2, 11]}

projections:
  Reduce16: {name: Projection_XR3R2SO2_XR3, connection: [Team16, Team16Sphere]}
  Drop16: {name: ProjectionSubspace, connection: [Team16Sphere, Team15]}
  Reduce15: {name: Projection_XR3R2SO2_XR3, connection: [Team15, Team15Sphere]}
  Drop15: {name: ProjectionSubspace, connection: [Team15Sphere, Team14]}
  Reduce14: {name: Projection_XR3R2SO2_XR3, connection: [Team14, Team14Sphere]}
  Drop14: {name: ProjectionSubspace, connection: [Team14Sphere, Team13]}
  Reduce13: {name: Projection_XR3R2SO2_XR3, connection: [Team13, Team13Sphere]}
  Drop13: {name: ProjectionSubspace, connection: [Team13Sphere, Team12]}
  Reduce12: {name: Projection_XR3R2SO2_XR3, connection: [Team12, Team12Sphere]}
  Drop12: {name: ProjectionSubspace, connection: [Team12Sphere, Team11]}
  Reduce11: {name: Projection_XR3R2SO2_XR3, connection: [Team11, Team11Sphere]}
  Drop11: {name: ProjectionSubspace, connection: [Team11Sphere, Team10]}
  Reduce10: {name: Projection_XR3R2SO2_XR3, connection: [Team10, Team10Sphere]}
  Drop10: {name: ProjectionSubspace, connection: [Team10Sphere, Team9]}
  Reduce9: {name: Projection_XR3R2SO2_XR3, connection: [Team9, Team9Sphere]}
  Drop9: {name: ProjectionSubspace, connection: [Team9Sphere, Team8]}
  Reduce8: {name: Projection_XR3R2SO2_XR3, connection: [Team8, Team8Sphere]}
  Drop8: {name: ProjectionSubspace, connection: [Team8Sphere, Team7]}
  Reduce7: {name: Projection_XR3R2SO2_XR3, connection: [Team7, Team7Sphere]}
  Drop7: {name: ProjectionSubspace, connection: [Team7Sphere, Team6]}
  Reduce6: {name: Projection_XR3R2SO2_XR3, connection: [Team6, Team6Sphere]}
  Drop6: {name: ProjectionSubspace, connection: [Team6Sphere, Team5]}
  Reduce5: {name: Projection_XR3R2SO2_XR3, connection: [Team5, Team5Sphere]}
  Drop5: {name: ProjectionSubspace, connection: [Team5Sphere, Team4]}
  Reduce4: {name: Projection_XR3R2SO2_XR3, connection: [Team4, Team4Sphere]}
  Drop4: {name: ProjectionSubspace, connection: [Team4Sphere, Team3]}
  Reduce3: {name: Projection_XR3R2SO2_XR3, connection: [Team3, Team3Sphere]}
  Drop3: {name: ProjectionSubspace, connection: [Team3Sphere, Team2]}
  Reduce2: {name: Projection_XR3R2SO2_XR3, connection: [Team2, Team2Sphere]}
  Drop2: {name: ProjectionSubspace, connection: [Team2Sphere, Drone1]}
  Reduce1: {name: Projection_R3R2SO2_R3, connection: [Drone1, Sphere1]}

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
