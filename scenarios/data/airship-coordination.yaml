# Drone Coordination ("airship"): eight zeppelins (ZeppelinRobot: x, y, z, yaw; pitch and roll stay
# 0) cross a 3 x 3 m room among five poles, from x = +1.5 to x = -1.5, in two layers (z 0.1 and 0.3) of
# four at y = -1, -0.3, 0.3, 1, heading 0. Bounds come from the URDF only: x, y in [-1.5, 1.5],
# z in [-0.5, 1.5] (scenario limits are ignored for this class). The zeppelin mesh is approximated by
# five boxes (robots/zeppelin_with_joints.urdf). Config quadruples go to Airship1..Airship8.
# Goal: within 0.5 (sum over the airships of R3 distance + yaw difference).
# Root only; see the -decomposition and -prioritization variants.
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
