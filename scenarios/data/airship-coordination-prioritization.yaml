# Drone Coordination ("airship"), prioritization tree: 16 factors alternating two sequential
# fibrations, as in the original: first the last airship's yaw is dropped (Projection_XR3SO2_XR3: it
# becomes a sphere of radius 0.05), then that sphere is dropped (ProjectionSubspace), down to Airship1
# and finally its sphere (Projection_R3SO2_R3). Priority Airship1, ..., Airship8; the config order
# follows the nesting (Airship1 first), the same as airship-coordination.yaml.
name: DroneCoordination

obstacles:
  Floor: {type: floor, height: -0.25, width: 3}
  # Five poles standing on the floor, all centred at z = 0 (cylinder size: [radius, height]).
  PoleCentre: {type: cylinder, position: [-0.5, 0, 0], size: [0.2, 1.5]}
  PoleFront: {type: cylinder, position: [0, 0.2, 0], size: [0.15, 1.0]}
  PoleWide: {type: cylinder, position: [-0.5, -0.3, 0], size: [0.3, 1.5]}
  PoleThin: {type: cylinder, position: [-1.0, 0.8, 0], size: [0.05, 2.5]}
  PoleShort: {type: cylinder, position: [-0.6, 1.2, 0], size: [0.08, 0.8]}

robots:
  Team8: {name: MultiRobot, robots: [Team7, Airship8], root: True}
  Team8Sphere: {name: MultiRobot, robots: [Team7, Sphere8]}
  Team7: {name: MultiRobot, robots: [Team6, Airship7]}
  Team7Sphere: {name: MultiRobot, robots: [Team6, Sphere7]}
  Team6: {name: MultiRobot, robots: [Team5, Airship6]}
  Team6Sphere: {name: MultiRobot, robots: [Team5, Sphere6]}
  Team5: {name: MultiRobot, robots: [Team4, Airship5]}
  Team5Sphere: {name: MultiRobot, robots: [Team4, Sphere5]}
  Team4: {name: MultiRobot, robots: [Team3, Airship4]}
  Team4Sphere: {name: MultiRobot, robots: [Team3, Sphere4]}
  Team3: {name: MultiRobot, robots: [Team2, Airship3]}
  Team3Sphere: {name: MultiRobot, robots: [Team2, Sphere3]}
  Team2: {name: MultiRobot, robots: [Airship1, Airship2]}
  Team2Sphere: {name: MultiRobot, robots: [Airship1, Sphere2]}
  Airship1: {name: ZeppelinRobot}
  Airship2: {name: ZeppelinRobot}
  Airship3: {name: ZeppelinRobot}
  Airship4: {name: ZeppelinRobot}
  Airship5: {name: ZeppelinRobot}
  Airship6: {name: ZeppelinRobot}
  Airship7: {name: ZeppelinRobot}
  Airship8: {name: ZeppelinRobot}
  Sphere1: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}
  Sphere2: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}
  Sphere3: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}
  Sphere4: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}
  Sphere5: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}
  Sphere6: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}
  Sphere7: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}
  Sphere8: {name: SphereRobot, radius: 0.05, lower_limits: [-1.5, -1.5, -0.5], upper_limits: [1.5, 1.5, 1.5]}

projections:
  Yaw8: {name: Projection_XR3SO2_XR3, connection: [Team8, Team8Sphere]}
  Drop8: {name: ProjectionSubspace, connection: [Team8Sphere, Team7]}
  Yaw7: {name: Projection_XR3SO2_XR3, connection: [Team7, Team7Sphere]}
  Drop7: {name: ProjectionSubspace, connection: [Team7Sphere, Team6]}
  Yaw6: {name: Projection_XR3SO2_XR3, connection: [Team6, Team6Sphere]}
  Drop6: {name: ProjectionSubspace, connection: [Team6Sphere, Team5]}
  Yaw5: {name: Projection_XR3SO2_XR3, connection: [Team5, Team5Sphere]}
  Drop5: {name: ProjectionSubspace, connection: [Team5Sphere, Team4]}
  Yaw4: {name: Projection_XR3SO2_XR3, connection: [Team4, Team4Sphere]}
  Drop4: {name: ProjectionSubspace, connection: [Team4Sphere, Team3]}
  Yaw3: {name: Projection_XR3SO2_XR3, connection: [Team3, Team3Sphere]}
  Drop3: {name: ProjectionSubspace, connection: [Team3Sphere, Team2]}
  Yaw2: {name: Projection_XR3SO2_XR3, connection: [Team2, Team2Sphere]}
  Drop2: {name: ProjectionSubspace, connection: [Team2Sphere, Airship1]}
  Yaw1: {name: Projection_R3SO2_R3, connection: [Airship1, Sphere1]}

problem:
  start:
    type: joint
    config: [1.5, -1, 0.1, 0,
             1.5, -0.3, 0.1, 0,
             1.5, 0.3, 0.1, 0,
             1.5, 1, 0.1, 0,
             1.5, -1, 0.3, 0,
             1.5, -0.3, 0.3, 0,
             1.5, 0.3, 0.3, 0,
             1.5, 1, 0.3, 0]
  goal:
    type: joint
    config: [-1.5, -1, 0.1, 0,
             -1.5, -0.3, 0.1, 0,
             -1.5, 0.3, 0.1, 0,
             -1.5, 1, 0.1, 0,
             -1.5, -1, 0.3, 0,
             -1.5, -0.3, 0.3, 0,
             -1.5, 0.3, 0.3, 0,
             -1.5, 1, 0.3, 0]
    threshold: 0.5
