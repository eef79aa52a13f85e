# Three mobile manipulators of forest-prioritization (Kuka1-3 swap round the centre pillar), its
# prioritization tree cut to them: a test case for the rest-pose fiber hint (tests/fiber_rest_test.cpp).
# Robot and mesh files resolve against the built-in scenario folder.
name: ThreeRobotForest

obstacles:
  Floor: {type: floor, height: -0.255, width: 5}
  # 21 pillars 0.25 x 0.25 x 2 (z in [-0.25, 1.75]) on the integer grid {-2..2}^2 except (+-1, +-1).
  Pillar1: {type: box, position: [-2, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar2: {type: box, position: [-1, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar3: {type: box, position: [0, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar4: {type: box, position: [1, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar5: {type: box, position: [2, 2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar6: {type: box, position: [-2, 1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar7: {type: box, position: [0, 1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar8: {type: box, position: [2, 1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar9: {type: box, position: [-2, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar10: {type: box, position: [-1, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar11: {type: box, position: [0, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar12: {type: box, position: [1, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar13: {type: box, position: [2, 0, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar14: {type: box, position: [-2, -1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar15: {type: box, position: [0, -1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar16: {type: box, position: [2, -1, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar17: {type: box, position: [-2, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar18: {type: box, position: [-1, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar19: {type: box, position: [0, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar20: {type: box, position: [1, -2, 0.75], size: [0.25, 0.25, 2.0]}
  Pillar21: {type: box, position: [2, -2, 0.75], size: [0.25, 0.25, 2.0]}

robots:
  Team3: {name: MultiRobot, robots: [Team2, Kuka3], root: True}
  Team3Base: {name: MultiRobot, robots: [Team2, Base3]}
  Team2: {name: MultiRobot, robots: [Kuka1, Kuka2]}
  Team2Base: {name: MultiRobot, robots: [Kuka1, Base2]}
  Kuka1: {name: MobileKukaRobot}
  Kuka2: {name: MobileKukaRobot}
  Kuka3: {name: MobileKukaRobot}
  Base1: {name: MobileKukaBase}
  Base2: {name: MobileKukaBase}
  Base3: {name: MobileKukaBase}

projections:
  Reduce3: {name: Projection_XSE2RN_XR2, connection: [Team3, Team3Base]}
  Drop3: {name: ProjectionSubspace, connection: [Team3Base, Team2]}
  Reduce2: {name: Projection_XSE2RN_XR2, connection: [Team2, Team2Base]}
  Drop2: {name: ProjectionSubspace, connection: [Team2Base, Kuka1]}
  Reduce1: {name: Projection_SE2RN_R2, connection: [Kuka1, Base1]}

problem:
  start:
    type: joint
    config: [-1, -1, 0, 0, 0, 0, 0, 0, 0, 0,
             1, 1, 0, 0, 0, 0, 0, 0, 0, 0,
             -1, 1, 0, 0, 0, 0, 0, 0, 0, 0]
  goal:
    type: joint
    config: [1, 1, 0, 0, 0, 0, 0, 0, 0, 0,
             -1, -1, 0, 0, 0, 0, 0, 0, 0, 0,
             1, -1, 0, 0, 0, 0, 0, 0, 0, 0]
    threshold: 1
