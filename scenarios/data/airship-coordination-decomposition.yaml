# Drone Coordination ("airship"), decomposition tree: a parallel fibration of the 32-DoF fleet onto
# the eight airships (4 DoF each), and each airship onto a sphere of radius 0.05 at its position (R3,
# the yaw dropped by Projection_RNSO2_RN). 17 factors. Problem as in airship-coordination.yaml.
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
  Fleet: {name: MultiRobot, robots: [Airship1, Airship2, Airship3, Airship4, Airship5, Airship6, Airship7, Airship8], root: True}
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
  Split: {name: ProjectionMultiRobot, parent: Fleet, children: [Airship1, Airship2, Airship3, Airship4, Airship5, Airship6, Airship7, Airship8]}
  Point1: {name: Projection_RNSO2_RN, connection: [Airship1, Sphere1]}
  Point2: {name: Projection_RNSO2_RN, connection: [Airship2, Sphere2]}
  Point3: {name: Projection_RNSO2_RN, connection: [Airship3, Sphere3]}
  Point4: {name: Projection_RNSO2_RN, connection: [Airship4, Sphere4]}
  Point5: {name: Projection_RNSO2_RN, connection: [Airship5, Sphere5]}
  Point6: {name: Projection_RNSO2_RN, connection: [Airship6, Sphere6]}
  Point7: {name: Projection_RNSO2_RN, connection: [Airship7, Sphere7]}
  Point8: {name: Projection_RNSO2_RN, connection: [Airship8, Sphere8]}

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
